# tests/glut — the GLUT library's tests (issue 8):
#   glut_headless  GlutDemo.c rendered headless twice (3 frames, timer, scripted key and menu):
#                  frames checked for content and determinism, the callback log for order.
#   glut_window    (label window) GlutDemo.c in a real GLFW/X11 window under xvfb-run; the window is
#                  read back with XGetImage and must equal the headless frame, and no libGL may be
#                  mapped into the process. Skips (return code 77) when xvfb-run is absent.
#   glut_headers_* the GLUT, freeglut and GLEW headers compile as C99 and C++20.
if(NOT TARGET gl_compat_glut)
  return()
endif()
pkg_check_modules(GLUT_TEST_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_executable(glut_demo GlutDemo.c)
target_link_libraries(glut_demo PRIVATE gl_compat::glut)
target_compile_options(glut_demo PRIVATE ${GL_COMPAT_WARNINGS})
set_target_properties(glut_demo PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)

add_executable(glut_check_headless CheckHeadless.cpp)
target_link_libraries(glut_check_headless PRIVATE PkgConfig::GLUT_TEST_OIIO)
target_compile_options(glut_check_headless PRIVATE ${GL_COMPAT_WARNINGS})
add_test(NAME glut_headless
  COMMAND glut_check_headless $<TARGET_FILE:glut_demo> ${CMAKE_CURRENT_BINARY_DIR}/headless)
set_tests_properties(glut_headless PROPERTIES LABELS glut TIMEOUT 120)

get_property(_glut_windowed GLOBAL PROPERTY GL_COMPAT_GLUT_WINDOWED)
if(_glut_windowed)
  find_package(X11 REQUIRED)
  add_executable(glut_demo_screenshot GlutDemo.c)
  target_compile_definitions(glut_demo_screenshot PRIVATE GL_COMPAT_TEST_SCREENSHOT=1)
  target_link_libraries(glut_demo_screenshot PRIVATE gl_compat::glut X11::X11 ${CMAKE_DL_LIBS})
  target_compile_definitions(glut_demo_screenshot PRIVATE _GNU_SOURCE=1)
  target_compile_options(glut_demo_screenshot PRIVATE ${GL_COMPAT_WARNINGS})
  set_target_properties(glut_demo_screenshot PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  add_executable(glut_compare_window CompareWindow.cpp)
  target_link_libraries(glut_compare_window PRIVATE PkgConfig::GLUT_TEST_OIIO)
  target_compile_options(glut_compare_window PRIVATE ${GL_COMPAT_WARNINGS})
  add_test(NAME glut_window
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_window_test.sh $<TARGET_FILE:glut_demo_screenshot>
            $<TARGET_FILE:glut_compare_window> ${CMAKE_CURRENT_BINARY_DIR}/window)
  set_tests_properties(glut_window PROPERTIES LABELS "window;glut" TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()

# The headers compile as C99 and C++20 (with the project's warnings and -pedantic).
set(_glut_hc_cpp ${CMAKE_CURRENT_BINARY_DIR}/GlutHeadersCompile.cpp)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/GlutHeadersCompile.c ${_glut_hc_cpp} COPYONLY)
foreach(_lang c cxx)
  set(_name glut_headers_compile_${_lang})
  if(_lang STREQUAL "c")
    add_executable(${_name} GlutHeadersCompile.c)
    set_target_properties(${_name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  else()
    add_executable(${_name} ${_glut_hc_cpp})
    set_target_properties(${_name} PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  endif()
  target_compile_options(${_name} PRIVATE ${GL_COMPAT_WARNINGS} -pedantic)
  target_link_libraries(${_name} PRIVATE gl_compat::glut)
  add_test(NAME ${_name} COMMAND ${_name})
  set_tests_properties(${_name} PROPERTIES LABELS glut ENVIRONMENT "GL_COMPAT_HEADLESS=1")
endforeach()

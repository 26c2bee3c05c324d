# tests/glut — the GLUT library's tests (issue 8):
#   glut_headless  GlutDemo.c rendered headless twice (3 frames, timer, scripted key and menu):
#                  frames checked for content and determinism, the callback log for order.
#   glut_window    (label window) GlutDemo.c in a real GLFW/X11 window under xvfb-run; the window is
#                  read back with XGetImage and must equal the headless frame, and no libGL may be
#                  mapped into the process. Skips (return code 77) when xvfb-run is absent.
#   glut_headers_* the GLUT, freeglut and GLEW headers compile as C99 and C++20.
# Not in sanitizer builds yet: under LeakSanitizer the X11/GLFW and OpenImageIO libraries' exit-time
# allocations have not been triaged (the Release build runs every test here).
if(NOT TARGET gl_compat_glut OR GL_COMPAT_SANITIZE)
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
# glut_subwindows: four subwindows composited into one headless frame, checked by CheckQuadrants.
add_executable(glut_subwindows GlutSubwindows.c)
target_link_libraries(glut_subwindows PRIVATE gl_compat::glut)
target_compile_options(glut_subwindows PRIVATE ${GL_COMPAT_WARNINGS})
set_target_properties(glut_subwindows PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
add_executable(glut_check_quadrants CheckQuadrants.cpp)
target_link_libraries(glut_check_quadrants PRIVATE PkgConfig::GLUT_TEST_OIIO)
target_compile_options(glut_check_quadrants PRIVATE ${GL_COMPAT_WARNINGS})
add_test(NAME glut_subwindows
  COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/sub' && mkdir -p '${CMAKE_CURRENT_BINARY_DIR}/sub' && cd '${CMAKE_CURRENT_BINARY_DIR}/sub' && GL_COMPAT_HEADLESS=2 GL_COMPAT_INPUT='0:mouse:left,down,40,36' GL_COMPAT_OUTPUT=sub%d.png '$<TARGET_FILE:glut_subwindows>' > log.txt && grep -q 'subwindow checks passed' log.txt && '$<TARGET_FILE:glut_check_quadrants>' sub1.png")
set_tests_properties(glut_subwindows PROPERTIES LABELS glut TIMEOUT 60)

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

# glut_dual: the same GLUT library built against Debian's OSMesa + GLU (headless only: the window
# backend is left out), rendering GlutDemo.c; its frames must match ours at the edge-tolerant bar
# of CompareFrames.cpp. Our GLUT headers come first on the include path, Debian's GL headers after.
include(${PROJECT_SOURCE_DIR}/cmake/DualBuild.cmake)
get_property(_glut_headless_sources GLOBAL PROPERTY GL_COMPAT_GLUT_HEADLESS_SOURCES)
if(GL_COMPAT_REF_OSMESA AND GL_COMPAT_REF_GLU AND NOT GL_COMPAT_SANITIZE AND _glut_headless_sources)
  set(_ref_inc ${CMAKE_CURRENT_BINARY_DIR}/ref_include)
  foreach(_h glut.h freeglut.h freeglut_std.h freeglut_ext.h glew.h)
    configure_file(${PROJECT_SOURCE_DIR}/include/gl_compat/GL/${_h} ${_ref_inc}/GL/${_h} COPYONLY)
  endforeach()
  add_library(glut_ref STATIC ${_glut_headless_sources})
  target_include_directories(glut_ref PUBLIC ${_ref_inc})
  target_compile_options(glut_ref PRIVATE ${GL_COMPAT_WARNINGS})
  target_link_libraries(glut_ref PUBLIC ${GL_COMPAT_REF_OSMESA} ${GL_COMPAT_REF_GLU} PRIVATE PkgConfig::GLUT_TEST_OIIO)
  add_executable(glut_demo_ref GlutDemo.c)
  target_link_libraries(glut_demo_ref PRIVATE glut_ref PkgConfig::GLUT_TEST_OIIO)
  set_target_properties(glut_demo_ref PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON LINKER_LANGUAGE CXX)
  add_executable(glut_compare_frames CompareFrames.cpp)
  target_link_libraries(glut_compare_frames PRIVATE PkgConfig::GLUT_TEST_OIIO)
  target_compile_options(glut_compare_frames PRIVATE ${GL_COMPAT_WARNINGS})
  add_test(NAME glut_dual
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_dual_test.sh $<TARGET_FILE:glut_demo> $<TARGET_FILE:glut_demo_ref>
            $<TARGET_FILE:glut_compare_frames> ${CMAKE_CURRENT_BINARY_DIR}/dual)
  set_tests_properties(glut_dual PROPERTIES LABELS glut TIMEOUT 120)

  # glut_dual_shapes: every solid shape (teapot included), ours against the reference.
  add_executable(glut_shapes GlutShapesDemo.c)
  target_link_libraries(glut_shapes PRIVATE gl_compat::glut)
  add_executable(glut_shapes_ref GlutShapesDemo.c)
  target_link_libraries(glut_shapes_ref PRIVATE glut_ref PkgConfig::GLUT_TEST_OIIO)
  foreach(_t glut_shapes glut_shapes_ref)
    target_compile_options(${_t} PRIVATE ${GL_COMPAT_WARNINGS})
    set_target_properties(${_t} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON LINKER_LANGUAGE CXX)
  endforeach()
  add_test(NAME glut_dual_shapes
    COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/shapes' && mkdir -p '${CMAKE_CURRENT_BINARY_DIR}/shapes' && cd '${CMAKE_CURRENT_BINARY_DIR}/shapes' && GL_COMPAT_HEADLESS=1 GL_COMPAT_OUTPUT=ours%d.png '$<TARGET_FILE:glut_shapes>' && GL_COMPAT_HEADLESS=1 GL_COMPAT_OUTPUT=ref%d.png '$<TARGET_FILE:glut_shapes_ref>' && '$<TARGET_FILE:glut_compare_frames>' ours0.png ref0.png")
  set_tests_properties(glut_dual_shapes PROPERTIES LABELS glut TIMEOUT 120)
  # glut_dual_wire_shapes: every glutWire* shape (lines), ours against the reference.
  add_test(NAME glut_dual_wire_shapes
    COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/wire' && mkdir -p '${CMAKE_CURRENT_BINARY_DIR}/wire' && cd '${CMAKE_CURRENT_BINARY_DIR}/wire' && GL_COMPAT_HEADLESS=1 GL_COMPAT_OUTPUT=ours%d.png '$<TARGET_FILE:glut_shapes>' wire && GL_COMPAT_HEADLESS=1 GL_COMPAT_OUTPUT=ref%d.png '$<TARGET_FILE:glut_shapes_ref>' wire && '$<TARGET_FILE:glut_compare_frames>' ours0.png ref0.png")
  set_tests_properties(glut_dual_wire_shapes PROPERTIES LABELS glut TIMEOUT 120)
endif()

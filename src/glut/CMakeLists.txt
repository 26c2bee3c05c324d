# src/glut — gl_compat_glut (alias gl_compat::glut): GLUT 3.7 + the freeglut extras on GLFW/X11,
# the headless runner (GL_COMPAT_HEADLESS) and the GLEW front, on top of gl_compat.
# GLFW comes from pkg-config glfw3; without it the library is headless-only (GlutNoWindow.cpp).
pkg_check_modules(GLUT_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(GLUT_GLFW IMPORTED_TARGET glfw3)
find_package(X11)

set(GL_COMPAT_GLUT_COMMON
  GlutWindow.cpp GlutMain.cpp GlutInput.cpp GlutMenu.cpp GlutQuery.cpp GlutHeadless.cpp
  GlutShapes.cpp GlutTeapot.cpp GlutFonts.cpp GlutFontData.cpp Glew.cpp)
if(GLUT_GLFW_FOUND AND X11_FOUND)
  set(GL_COMPAT_GLUT_BACKEND GlutX11.cpp GlutPopup.cpp)
  set(_glut_windowed ON)
else()
  message(STATUS "gl_compat_glut: glfw3 or X11 not found, building the headless GLUT only")
  set(GL_COMPAT_GLUT_BACKEND GlutNoWindow.cpp)
  set(_glut_windowed OFF)
endif()
# The list is kept for the headless GLUT built against the reference OSMesa (tests/glut).
set(GL_COMPAT_GLUT_HEADLESS_SOURCES ${GL_COMPAT_GLUT_COMMON} GlutNoWindow.cpp)
list(TRANSFORM GL_COMPAT_GLUT_HEADLESS_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
# Global properties: tests/ reads them (directory variables do not reach it).
set_property(GLOBAL PROPERTY GL_COMPAT_GLUT_HEADLESS_SOURCES ${GL_COMPAT_GLUT_HEADLESS_SOURCES})
set_property(GLOBAL PROPERTY GL_COMPAT_GLUT_WINDOWED ${_glut_windowed})

add_library(gl_compat_glut SHARED ${GL_COMPAT_GLUT_COMMON} ${GL_COMPAT_GLUT_BACKEND})
target_compile_options(gl_compat_glut PRIVATE ${GL_COMPAT_WARNINGS} -fvisibility=hidden)
target_include_directories(gl_compat_glut PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/gl_compat>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gl_compat>)
target_link_libraries(gl_compat_glut PUBLIC gl_compat PRIVATE PkgConfig::GLUT_OIIO)
if(GLUT_GLFW_FOUND AND X11_FOUND)
  target_link_libraries(gl_compat_glut PRIVATE PkgConfig::GLUT_GLFW X11::X11)
endif()
set_target_properties(gl_compat_glut PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
add_library(gl_compat::glut ALIAS gl_compat_glut)

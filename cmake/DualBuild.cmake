# cmake/DualBuild.cmake — build one set of GL sources twice: against gl_compat, and against
# Debian's OSMesa + GLU (the reference). The two never share a process: both export glTexImage2D.
#
#   gl_compat_dual_program(NAME SOURCES a.cpp b.cpp [OURS_LIBS ...] [REF_LIBS ...])
#
# creates NAME_ours (our headers first on the include path, linked with gl_compat, defines
# GL_COMPAT_OURS=1) and NAME_ref (Debian's /usr/include/GL headers, linked with -lOSMesa -lGLU
# only: never libGL or libOpenGL, nor CMake's OpenGL::GL target, which make Debian's libGLU
# draw through the wrong library — SPEC_NOTES section 0).
find_library(GL_COMPAT_REF_OSMESA OSMesa)
find_library(GL_COMPAT_REF_GLU GLU)

function(gl_compat_dual_program NAME)
  cmake_parse_arguments(P "" "" "SOURCES;OURS_LIBS;REF_LIBS" ${ARGN})
  add_executable(${NAME}_ours ${P_SOURCES})
  target_link_libraries(${NAME}_ours PRIVATE gl_compat ${P_OURS_LIBS})
  target_compile_definitions(${NAME}_ours PRIVATE GL_COMPAT_OURS=1)
  target_compile_options(${NAME}_ours PRIVATE ${GL_COMPAT_WARNINGS})
  if(GL_COMPAT_REF_OSMESA AND GL_COMPAT_REF_GLU AND NOT GL_COMPAT_SANITIZE)
    add_executable(${NAME}_ref ${P_SOURCES})
    target_link_libraries(${NAME}_ref PRIVATE ${GL_COMPAT_REF_OSMESA} ${GL_COMPAT_REF_GLU} ${P_REF_LIBS})
    target_compile_options(${NAME}_ref PRIVATE ${GL_COMPAT_WARNINGS})
  endif()
endfunction()

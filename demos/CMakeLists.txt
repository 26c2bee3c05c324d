# demos/CMakeLists.txt — the six classic GLUT texture demos (issue 8 "First demos"), each built
# against gl_compat::glut (demo_NAME) and, when tests/glut has built the reference GLUT (glut_ref:
# the same GLUT sources on Debian's OSMesa + libGLU), against the reference too (demo_NAME_ref),
# for the conformance runner's program mode (conformance/programs/programs.txt).
#   demo_NAME_headless (ctest, label glut): two headless frames, checked by demo_check_frames.
# Not in the lean (sanitizer) tree: it builds the library, unit tests and our conformance side only.
if(NOT TARGET gl_compat_glut OR GL_COMPAT_LEAN)
  return()
endif()

set(GL_COMPAT_DEMOS
  texcube TexCube.c
  teapot ChromeTeapot.c
  cubeenv CubeEnv.c
  terrain FogTerrain.c
  trees BillboardTrees.c
  quadrics LitQuadrics.c)

if(GL_COMPAT_BUILD_TESTS AND NOT GL_COMPAT_SANITIZE)
  pkg_check_modules(DEMO_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  add_executable(demo_check_frames CheckFrames.cpp)
  target_link_libraries(demo_check_frames PRIVATE PkgConfig::DEMO_OIIO)
  target_compile_options(demo_check_frames PRIVATE ${GL_COMPAT_WARNINGS})
endif()

while(GL_COMPAT_DEMOS)
  list(POP_FRONT GL_COMPAT_DEMOS _name _src)
  add_executable(demo_${_name} ${_src})
  target_link_libraries(demo_${_name} PRIVATE gl_compat::glut m)
  if(TARGET glut_ref)
    add_executable(demo_${_name}_ref ${_src})
    target_link_libraries(demo_${_name}_ref PRIVATE glut_ref m)
    set_target_properties(demo_${_name}_ref PROPERTIES LINKER_LANGUAGE CXX)
  endif()
  foreach(_t demo_${_name} demo_${_name}_ref)
    if(TARGET ${_t})
      target_compile_options(${_t} PRIVATE ${GL_COMPAT_WARNINGS})
      set_target_properties(${_t} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
    endif()
  endforeach()
  if(TARGET demo_check_frames)
    set(_dir ${CMAKE_CURRENT_BINARY_DIR}/headless_${_name})
    add_test(NAME demo_${_name}_headless
      COMMAND sh -c "rm -rf '${_dir}' && mkdir -p '${_dir}' && cd '${_dir}' && env -u DISPLAY GL_COMPAT_HEADLESS=2 GL_COMPAT_OUTPUT=f%d.png '$<TARGET_FILE:demo_${_name}>' && '$<TARGET_FILE:demo_check_frames>' 256 256 f0.png f1.png")
    set_tests_properties(demo_${_name}_headless PROPERTIES LABELS glut TIMEOUT 60)
  endif()
endwhile()

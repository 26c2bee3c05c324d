# tests/glu/CMakeLists.txt — GLU mipmaps byte for byte against Debian's libGLU: the same dump
# program built against us and against -lOSMesa -lGLU (cmake/DualBuild.cmake), and a CTest test
# that runs both and compares every level of every case.
include(${PROJECT_SOURCE_DIR}/cmake/DualBuild.cmake)
gl_compat_dual_program(glu_mipmap_dump SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/GluMipmapDump.cpp)
add_executable(glu_mipmap_compare ${CMAKE_CURRENT_SOURCE_DIR}/GluMipmapCompare.cpp)
target_compile_options(glu_mipmap_compare PRIVATE ${GL_COMPAT_WARNINGS})
if(TARGET glu_mipmap_dump_ref)
  set(GLU_OUT ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME glu_mipmaps_bytewise
    COMMAND sh -c "\"$0\" \"$3/ours.bin\" && \"$1\" \"$3/ref.bin\" && \"$2\" \"$3/ours.bin\" \"$3/ref.bin\""
            $<TARGET_FILE:glu_mipmap_dump_ours> $<TARGET_FILE:glu_mipmap_dump_ref>
            $<TARGET_FILE:glu_mipmap_compare> ${GLU_OUT})
  set_tests_properties(glu_mipmaps_bytewise PROPERTIES LABELS unit TIMEOUT 120)
endif()

# tests/glu/CMakeLists.txt — GLU byte for byte against Debian's libGLU. Mipmaps: the same dump
# program built against us and against -lOSMesa -lGLU (cmake/DualBuild.cmake), and a CTest test
# that runs both and compares every level of every case. Quadrics: QuadricTrace.cpp defines the
# GL calls GLU makes and records them; built with our src/glu/GluQuadric*.cpp and with Debian's
# -lGLU alone (no GL library: the program's own glBegin/glVertex3f... satisfy libGLU), the two
# recordings must be identical.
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

file(GLOB GLU_QUADRIC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/glu/GluQuadric*.cpp)
add_executable(glu_quadric_trace_ours ${CMAKE_CURRENT_SOURCE_DIR}/QuadricTrace.cpp ${GLU_QUADRIC_SOURCES})
target_include_directories(glu_quadric_trace_ours PRIVATE ${PROJECT_SOURCE_DIR}/include/gl_compat ${PROJECT_SOURCE_DIR}/src)
target_compile_options(glu_quadric_trace_ours PRIVATE ${GL_COMPAT_WARNINGS})
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(glu_quadric_trace_ours PRIVATE -march=x86-64-v2)  # as the library
endif()
if(GL_COMPAT_REF_GLU AND NOT GL_COMPAT_SANITIZE)
  add_executable(glu_quadric_trace_ref ${CMAKE_CURRENT_SOURCE_DIR}/QuadricTrace.cpp)
  target_link_libraries(glu_quadric_trace_ref PRIVATE ${GL_COMPAT_REF_GLU})
  target_compile_options(glu_quadric_trace_ref PRIVATE ${GL_COMPAT_WARNINGS})
  add_test(NAME glu_quadrics_trace
    COMMAND sh -c "\"$0\" \"$2/quadric_ours.txt\" && \"$1\" \"$2/quadric_ref.txt\" && cmp \"$2/quadric_ours.txt\" \"$2/quadric_ref.txt\""
            $<TARGET_FILE:glu_quadric_trace_ours> $<TARGET_FILE:glu_quadric_trace_ref> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(glu_quadrics_trace PROPERTIES LABELS unit TIMEOUT 120)
endif()

# Tessellation: TessTrace.cpp records the callbacks of ~40 polygons; built with our
# src/glu/GluTess*.cpp and with Debian's -lGLU alone, then `glu_tess_trace_ours --compare`
# checks what must agree (covered region, boundary loops, combine positions, errors).
file(GLOB GLU_TESS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/glu/GluTess*.cpp)
add_executable(glu_tess_trace_ours ${CMAKE_CURRENT_SOURCE_DIR}/TessTrace.cpp ${GLU_TESS_SOURCES})
target_include_directories(glu_tess_trace_ours PRIVATE ${PROJECT_SOURCE_DIR}/include/gl_compat ${PROJECT_SOURCE_DIR}/src)
target_compile_options(glu_tess_trace_ours PRIVATE ${GL_COMPAT_WARNINGS})
add_test(NAME glu_tess_bad_input COMMAND glu_tess_trace_ours --fuzz 20000)
set_tests_properties(glu_tess_bad_input PROPERTIES LABELS unit TIMEOUT 300)
if(GL_COMPAT_REF_GLU AND NOT GL_COMPAT_SANITIZE)
  add_executable(glu_tess_trace_ref ${CMAKE_CURRENT_SOURCE_DIR}/TessTrace.cpp)
  target_link_libraries(glu_tess_trace_ref PRIVATE ${GL_COMPAT_REF_GLU})
  target_compile_options(glu_tess_trace_ref PRIVATE ${GL_COMPAT_WARNINGS})
  add_test(NAME glu_tess_trace
    COMMAND sh -c "\"$0\" \"$2/tess_ours.txt\" && \"$1\" \"$2/tess_ref.txt\" && \"$0\" --compare \"$2/tess_ours.txt\" \"$2/tess_ref.txt\""
            $<TARGET_FILE:glu_tess_trace_ours> $<TARGET_FILE:glu_tess_trace_ref> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(glu_tess_trace PROPERTIES LABELS unit TIMEOUT 300)
endif()

# The library: one object library, linked into a shared and a static library (compiled once).
file(GLOB_RECURSE GL_COMPAT_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# GLUT is its own library on top of this one (src/glut/CMakeLists.txt).
list(FILTER GL_COMPAT_SOURCES EXCLUDE REGEX "/src/glut/")

# Generated: stubs for every declared entry point not implemented yet, the proc-address table
# and the coverage table. tools/gen_dispatch.py scans the sources for GLAPIENTRY definitions.
# With tools/list_commands.txt it also writes the display-list layer (tools/gen_lists.py): the
# public entry points of the commands a list records (ListWrappers.cpp), their replay
# (ListReplay.cpp), the opcodes (ListOps.h) and ExecNames.h, force-included below, which renames
# the hand-written definitions of those commands gl_compat_exec_glFoo.
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GEN_LIST_FILES ${GEN_DIR}/ExecNames.h ${GEN_DIR}/ListOps.h ${GEN_DIR}/ListWrappers.cpp
                   ${GEN_DIR}/ListReplay.cpp)
file(GLOB_RECURSE GL_COMPAT_TEST_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/conformance/cases/*.cpp)
add_custom_command(
  OUTPUT ${GEN_DIR}/Dispatch.cpp ${GEN_DIR}/coverage.md ${GEN_LIST_FILES}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/gen_dispatch.py
          --include ${PROJECT_SOURCE_DIR}/include/gl_compat
          --sources ${PROJECT_SOURCE_DIR}/src
          --tests ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/conformance/cases
          --out-cpp ${GEN_DIR}/Dispatch.cpp --out-coverage ${GEN_DIR}/coverage.md
          --list-table ${PROJECT_SOURCE_DIR}/tools/list_commands.txt
          --dlist-sources ${CMAKE_CURRENT_SOURCE_DIR}/state/dlist
  DEPENDS ${PROJECT_SOURCE_DIR}/tools/gen_dispatch.py ${PROJECT_SOURCE_DIR}/tools/gen_lists.py
          ${PROJECT_SOURCE_DIR}/tools/list_commands.txt ${GL_COMPAT_SOURCES} ${GL_COMPAT_TEST_SOURCES}
          ${PROJECT_SOURCE_DIR}/include/gl_compat/GL/gl.h ${PROJECT_SOURCE_DIR}/include/gl_compat/GL/glext.h
          ${PROJECT_SOURCE_DIR}/include/gl_compat/GL/glu.h
          ${PROJECT_SOURCE_DIR}/include/gl_compat/gl_compat.h
          ${PROJECT_SOURCE_DIR}/include/gl_compat/gl_compat_texmap.h
  COMMENT "Generating entry-point stubs and coverage table")

add_library(gl_compat_obj OBJECT ${GL_COMPAT_SOURCES} ${GEN_DIR}/Dispatch.cpp ${GEN_LIST_FILES})
target_include_directories(gl_compat_obj
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/gl_compat>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# Every library source sees the exec names of the recorded commands; GLU and the generated
# files keep the public names (GLU's calls inside glNewList/glEndList are recorded, as on Mesa).
target_compile_options(gl_compat_obj PRIVATE "SHELL:-include ${GEN_DIR}/ExecNames.h")
set(GL_COMPAT_PUBLIC_NAME_SOURCES ${GEN_DIR}/Dispatch.cpp ${GEN_DIR}/ListWrappers.cpp ${GEN_DIR}/ListReplay.cpp)
foreach(f ${GL_COMPAT_SOURCES})
  if(f MATCHES "/src/glu/")
    list(APPEND GL_COMPAT_PUBLIC_NAME_SOURCES ${f})
  endif()
endforeach()
set_property(SOURCE ${GL_COMPAT_PUBLIC_NAME_SOURCES} APPEND PROPERTY COMPILE_DEFINITIONS GL_COMPAT_PUBLIC_NAMES=1)
target_compile_options(gl_compat_obj PRIVATE ${GL_COMPAT_WARNINGS} -fvisibility=hidden)
target_compile_definitions(gl_compat_obj PRIVATE GL_COMPAT_BUILDING=1)
# SSE4.2 is the floor (DESIGN.md: runtime dispatch to AVX2/AVX-512 above an SSE4 fallback);
# x86-64-v2 brings no FMA, so rounding does not change with the target.
# Highway's SSE4 target also demands AES and CLMUL, which x86-64-v2 lacks: without
# HWY_DISABLE_PCLMUL_AES every Highway operation would compile for SSE2 (measured: the bilinear
# sampler ran at 70-80 Mpixel/s instead of 100-118). We use neither instruction.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(gl_compat_obj PRIVATE -march=x86-64-v2)
  target_compile_definitions(gl_compat_obj PRIVATE HWY_DISABLE_PCLMUL_AES=1)
endif()

# The fused cores are flattened AVX2 template instances: instrumented by ASan+UBSan, GCC 12
# spends over 20 minutes and 2 GB on each of their two files (measured; 28 s uninstrumented), so
# the sanitizer build compiles those two without instrumentation. They are checked bit for bit
# against the instrumented quad pipeline by FusedPathTest.
if(GL_COMPAT_SANITIZE)
  set_source_files_properties(raster/FusedCoresExact.cpp raster/FusedCoresLlvmpipe.cpp
                              PROPERTIES COMPILE_OPTIONS "-fno-sanitize=all")
endif()

add_library(gl_compat SHARED $<TARGET_OBJECTS:gl_compat_obj>)
add_library(gl_compat_static STATIC $<TARGET_OBJECTS:gl_compat_obj>)
set_target_properties(gl_compat_static PROPERTIES OUTPUT_NAME gl_compat)
set_target_properties(gl_compat PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
foreach(t gl_compat gl_compat_static)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/gl_compat>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gl_compat>)
  target_link_libraries(${t} PRIVATE Threads::Threads m)
endforeach()
find_package(Threads REQUIRED)
add_library(gl_compat::gl_compat ALIAS gl_compat)
add_library(gl_compat::gl_compat_static ALIAS gl_compat_static)

# GLUT on GLFW and the headless runner (issue 8): a separate library, gl_compat_glut.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/glut/CMakeLists.txt)
  add_subdirectory(glut)
endif()

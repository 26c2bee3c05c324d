# tests/install/run_install_test.cmake — the install test (cmake -P; registered by InstallTest.cmake).
# Installs the build tree into a fresh prefix, checks the installed layout, then builds and runs
# tests/install/consumer/consumer.c against that prefix four ways:
#   cmake_shared   CMake project, find_package(gl_compat) → gl_compat::gl_compat
#   cmake_static   the same project                     → gl_compat::gl_compat_static
#                  (the project is C only: the target must bring the C++ runtime itself)
#   pkgconfig      cc consumer.c $(pkg-config --cflags --libs gl_compat)
#   pkgconfig_static  cc consumer.c $(pkg-config --static --cflags --libs gl_compat), with
#                  -lgl_compat turned into -l:libgl_compat.a (the linker prefers the .so otherwise)
# and checks that the static programs do not need libgl_compat.so.
#
# Variables: BUILD_DIR, CONSUMER_DIR, WORK_DIR (wiped first; the prefix is WORK_DIR/prefix),
# GENERATOR, C_COMPILER, PKG_CONFIG, READELF (may be empty), CONFIG (may be empty),
# LIBDIR (CMAKE_INSTALL_LIBDIR), INCLUDEDIR (CMAKE_INSTALL_INCLUDEDIR), VERSION.
cmake_minimum_required(VERSION 3.25)
foreach(v BUILD_DIR CONSUMER_DIR WORK_DIR GENERATOR C_COMPILER PKG_CONFIG LIBDIR INCLUDEDIR VERSION)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "install test: ${v} not set")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# Run a command; on failure print its output and stop. OUT receives stdout.
function(run step)
  cmake_parse_arguments(R "" "OUT" "COMMAND" ${ARGN})
  execute_process(COMMAND ${R_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${R_COMMAND}")
    message(FATAL_ERROR "install test: ${step} failed (${rc})\n  ${cmd}\n${out}\n${err}")
  endif()
  message(STATUS "ok: ${step}")
  if(R_OUT)
    set(${R_OUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

# 1. Install.
set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
run(install COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${config_args})

set(libdir ${prefix}/${LIBDIR})
foreach(f ${INCLUDEDIR}/gl_compat/gl_compat.h ${INCLUDEDIR}/gl_compat/GL/gl.h
          ${INCLUDEDIR}/gl_compat/GL/glext.h ${INCLUDEDIR}/gl_compat/GL/glu.h
          ${INCLUDEDIR}/gl_compat/GL/osmesa.h
          ${LIBDIR}/libgl_compat.so ${LIBDIR}/libgl_compat.a
          ${LIBDIR}/cmake/gl_compat/gl_compatConfig.cmake
          ${LIBDIR}/cmake/gl_compat/gl_compatConfigVersion.cmake
          ${LIBDIR}/cmake/gl_compat/gl_compatTargets.cmake
          ${LIBDIR}/pkgconfig/gl_compat.pc)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install test: ${prefix}/${f} was not installed")
  endif()
endforeach()
# Nothing internal (the object library, the generated sources) leaks into the exported targets.
file(READ ${libdir}/cmake/gl_compat/gl_compatTargets.cmake targets)
if(targets MATCHES "gl_compat_obj|generated|${BUILD_DIR}")
  message(FATAL_ERROR "install test: gl_compatTargets.cmake names build-tree internals")
endif()
if(READELF)
  run(soname COMMAND ${READELF} -d ${libdir}/libgl_compat.so OUT dyn)
  if(NOT dyn MATCHES "SONAME\\)[^\n]*\\[libgl_compat\\.so\\.[0-9]+\\]")
    message(FATAL_ERROR "install test: libgl_compat.so has no SONAME libgl_compat.so.N\n${dyn}")
  endif()
endif()

function(check_static exe)
  if(READELF)
    run("${exe}: readelf" COMMAND ${READELF} -d ${exe} OUT dyn)
    if(dyn MATCHES "libgl_compat\\.so")
      message(FATAL_ERROR "install test: ${exe} should link libgl_compat.a but needs libgl_compat.so")
    endif()
  endif()
endfunction()

# 2. CMake consumer: find_package from the prefix only (no package registry, no system copy).
set(cbuild ${WORK_DIR}/cmake)
run("cmake consumer: configure" COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${cbuild} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=${C_COMPILER}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
file(STRINGS ${cbuild}/CMakeCache.txt found REGEX "^gl_compat_DIR:")
if(NOT found STREQUAL "gl_compat_DIR:PATH=${libdir}/cmake/gl_compat")
  message(FATAL_ERROR "install test: find_package found '${found}', not the test prefix")
endif()
run("cmake consumer: build" COMMAND ${CMAKE_COMMAND} --build ${cbuild})
run("cmake consumer: run shared" COMMAND ${cbuild}/consumer_shared)
check_static(${cbuild}/consumer_static)
run("cmake consumer: run static" COMMAND ${cbuild}/consumer_static)

# 3. pkg-config consumer, as a Makefile would do it.
set(pcenv ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${libdir}/pkgconfig)
run("pkg-config --modversion" COMMAND ${pcenv} ${PKG_CONFIG} --modversion gl_compat OUT modversion)
string(STRIP "${modversion}" modversion)
if(NOT modversion STREQUAL VERSION)
  message(FATAL_ERROR "install test: pkg-config says version ${modversion}, the build is ${VERSION}")
endif()
run("pkg-config --cflags --libs" COMMAND ${pcenv} ${PKG_CONFIG} --cflags --libs gl_compat OUT flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
if(NOT "-I${prefix}/${INCLUDEDIR}/gl_compat" IN_LIST flags)
  message(FATAL_ERROR "install test: pkg-config --cflags lacks -I${prefix}/${INCLUDEDIR}/gl_compat: ${flags}")
endif()
run("pkgconfig consumer: compile" COMMAND ${C_COMPILER} ${CONSUMER_DIR}/consumer.c ${flags}
    -o ${WORK_DIR}/consumer_pc)
run("pkgconfig consumer: run" COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${libdir}
    ${WORK_DIR}/consumer_pc)

run("pkg-config --static" COMMAND ${pcenv} ${PKG_CONFIG} --static --cflags --libs gl_compat OUT sflags)
separate_arguments(sflags UNIX_COMMAND "${sflags}")
list(TRANSFORM sflags REPLACE "^-lgl_compat$" "-l:libgl_compat.a")
run("pkgconfig static consumer: compile" COMMAND ${C_COMPILER} ${CONSUMER_DIR}/consumer.c ${sflags}
    -o ${WORK_DIR}/consumer_pc_static)
check_static(${WORK_DIR}/consumer_pc_static)
run("pkgconfig static consumer: run" COMMAND ${WORK_DIR}/consumer_pc_static)

file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "install test: all passed (prefix removed)")

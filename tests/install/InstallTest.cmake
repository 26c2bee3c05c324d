# tests/install/InstallTest.cmake — include() it from tests/CMakeLists.txt. Registers the CTest
# test `install` (LABELS install): tests/install/run_install_test.cmake installs this build into
# BUILD/tests/install/work/prefix and builds and runs tests/install/consumer against it with
# find_package and with pkg-config, shared and static.
# Not in sanitizer builds: an instrumented library needs instrumented consumers.
if(GL_COMPAT_SANITIZE)
  return()
endif()
find_program(GL_COMPAT_READELF NAMES readelf)
add_test(NAME install
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_LIST_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install/work
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE}
    -DREADELF=${GL_COMPAT_READELF}
    -DCONFIG=$<CONFIG>
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
    -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_LIST_DIR}/run_install_test.cmake)
set_tests_properties(install PROPERTIES LABELS install TIMEOUT 600)

# Unit tests: GoogleTest, fast, need no reference.
find_package(GTest REQUIRED)
file(GLOB GL_COMPAT_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
if(GL_COMPAT_UNIT_TESTS)
  add_executable(gl_compat_tests ${GL_COMPAT_UNIT_TESTS})
  target_link_libraries(gl_compat_tests PRIVATE gl_compat_static GTest::gtest_main Threads::Threads)
  target_include_directories(gl_compat_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(gl_compat_tests PRIVATE ${GL_COMPAT_WARNINGS})
  # ExtensionsTest reads the public headers' extension blocks.
  target_compile_definitions(gl_compat_tests PRIVATE
    GL_COMPAT_HEADER_DIR="${PROJECT_SOURCE_DIR}/include/gl_compat")
  # LanesTest checks the library's SIMD helpers as the library builds them (src/CMakeLists.txt).
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/unit/LanesTest.cpp PROPERTIES
      COMPILE_OPTIONS "-march=x86-64-v2" COMPILE_DEFINITIONS "HWY_DISABLE_PCLMUL_AES=1")
  endif()
  include(GoogleTest)
  gtest_discover_tests(gl_compat_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()

# The public headers compile as C99 and C++20, with and without GL_GLEXT_PROTOTYPES.
include(${CMAKE_CURRENT_SOURCE_DIR}/headers/HeadersCompile.cmake)

# Installs this build into a temporary prefix and builds a consumer with find_package and pkg-config.
include(${CMAKE_CURRENT_SOURCE_DIR}/install/InstallTest.cmake)

# GLU mipmaps byte for byte against Debian's libGLU.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/glu ${CMAKE_CURRENT_BINARY_DIR}/glu)

# Stress tests (issue 5): numerical stability at the extremes, label `stress`.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/stress ${CMAKE_CURRENT_BINARY_DIR}/stress)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/glut ${CMAKE_CURRENT_BINARY_DIR}/glut)  # GLUT tests (issue 8), labels glut/window

# gl_compat — OpenGL 1.x fixed function on a CPU rasterizer.
cmake_minimum_required(VERSION 3.25)
project(gl_compat VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(GL_COMPAT_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(GL_COMPAT_WERROR "Treat warnings as errors" ON)
option(GL_COMPAT_LEAN "Sanitizer build: library, unit tests and our conformance side only" OFF)
option(GL_COMPAT_BUILD_TESTS "Build tests and conformance" ON)

# Bit-identical output whatever the SIMD target: no silent fused multiply-adds (DESIGN.md Numerics).
add_compile_options(-ffp-contract=off)
set(GL_COMPAT_WARNINGS -Wall -Wextra -Wno-unused-parameter)
if(GL_COMPAT_WERROR)
  list(APPEND GL_COMPAT_WARNINGS -Werror)
endif()
if(GL_COMPAT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(PkgConfig REQUIRED)
include(GNUInstallDirs)

add_subdirectory(src)
add_subdirectory(apps)
include(cmake/Install.cmake OPTIONAL)  # install rules, CMake package, pkg-config file
if(GL_COMPAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(conformance)
  if(NOT GL_COMPAT_LEAN)
    add_subdirectory(bench)
  endif()
endif()
add_subdirectory(demos)  # the GLUT texture demos (demos/README.md); after tests/ for glut_ref

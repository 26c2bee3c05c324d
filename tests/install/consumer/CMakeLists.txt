# tests/install/consumer — a project outside the gl_compat tree that takes gl_compat the way a
# user would: find_package(gl_compat REQUIRED) from an installed prefix (CMAKE_PREFIX_PATH).
# Builds consumer.c twice: against gl_compat::gl_compat (shared) and gl_compat::gl_compat_static.
cmake_minimum_required(VERSION 3.16)
# C only, like most legacy GL programs: the static target must then bring the C++ runtime itself.
project(gl_compat_consumer LANGUAGES C)

find_package(gl_compat 0.1 REQUIRED)

add_executable(consumer_shared consumer.c)
target_link_libraries(consumer_shared PRIVATE gl_compat::gl_compat)

add_executable(consumer_static consumer.c)
target_link_libraries(consumer_static PRIVATE gl_compat::gl_compat_static)

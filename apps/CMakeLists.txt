# The main job: render the built-in showcase scene headless to a PNG.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_executable(gl_compat_showcase showcase.cpp)
target_link_libraries(gl_compat_showcase PRIVATE gl_compat PkgConfig::OIIO)
target_compile_options(gl_compat_showcase PRIVATE ${GL_COMPAT_WARNINGS})

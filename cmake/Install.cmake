# cmake/Install.cmake — install rules: public headers, the shared and static libraries, the CMake
# package (find_package(gl_compat) → gl_compat::gl_compat, gl_compat::gl_compat_static) and the
# pkg-config file (pkg-config gl_compat). Included from the top-level CMakeLists.txt after src/.
#
#   cmake --install BUILD --prefix P
#     P/include/gl_compat/{gl_compat.h,GL/*.h}     consumers get -I P/include/gl_compat, so
#                                                  <GL/gl.h> is ours, not /usr/include/GL/gl.h
#     P/lib/libgl_compat.so.0.1.0 (+ .so.0, .so)   SONAME libgl_compat.so.0
#     P/lib/libgl_compat.a
#     P/lib/cmake/gl_compat/gl_compatConfig.cmake, gl_compatConfigVersion.cmake,
#                           gl_compatTargets*.cmake
#     P/lib/pkgconfig/gl_compat.pc
#     P/lib/libgl_compat_glut.so.0.1.0 (+ .so.0, .so)  GLUT + GLEW (src/glut), when built; exported
#                                                  as gl_compat::glut in the same package
#     P/lib/pkgconfig/gl_compat_glut.pc            pkg-config gl_compat_glut (Requires: gl_compat)
#
# The object library gl_compat_obj is only compiled into the two libraries through
# $<TARGET_OBJECTS:...>; it is not a link dependency of either, so it is neither installed nor
# exported. The libraries link Threads::Threads and m privately: the shared library carries them as
# DT_NEEDED; the exported static target lists them as $<LINK_ONLY:...>, which is why the package
# config calls find_dependency(Threads).
include(CMakePackageConfigHelpers)

# The C++ runtime a C program must link with libgl_compat.a (pkg-config --static, and the static
# CMake target when the consumer links with the C driver). GCC's libstdc++ unless told otherwise.
set(GL_COMPAT_CXX_RUNTIME stdc++ CACHE STRING "C++ runtime library named for static C consumers")

set(GL_COMPAT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/gl_compat
    CACHE STRING "Where gl_compatConfig.cmake goes, relative to the prefix")

# Every public header under include/gl_compat (GL/gl.h, glext.h, glu.h, osmesa.h, gl_compat.h and
# whatever joins them later, e.g. GL/glut.h), keeping the gl_compat/ level.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/gl_compat
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT gl_compat_development
        FILES_MATCHING PATTERN "*.h")

# The include directory itself comes from the targets' $<INSTALL_INTERFACE:...> in src/CMakeLists.txt
# (include/gl_compat); EXPORT_NAME keeps the exported names equal to the in-tree aliases.
set_target_properties(gl_compat PROPERTIES EXPORT_NAME gl_compat)
set_target_properties(gl_compat_static PROPERTIES EXPORT_NAME gl_compat_static)
install(TARGETS gl_compat gl_compat_static
        EXPORT gl_compatTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
                COMPONENT gl_compat_runtime
                NAMELINK_COMPONENT gl_compat_development
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT gl_compat_development
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gl_compat_runtime)

# The GLUT library (src/glut/CMakeLists.txt), in the same export set: find_package(gl_compat) then
# gl_compat::glut. It links GLFW, X11 and OpenImageIO privately (a shared library's DT_NEEDED).
if(TARGET gl_compat_glut)
  set_target_properties(gl_compat_glut PROPERTIES EXPORT_NAME glut)
  install(TARGETS gl_compat_glut
          EXPORT gl_compatTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
                  COMPONENT gl_compat_runtime
                  NAMELINK_COMPONENT gl_compat_development)
endif()

install(EXPORT gl_compatTargets
        NAMESPACE gl_compat::
        FILE gl_compatTargets.cmake
        DESTINATION ${GL_COMPAT_INSTALL_CMAKEDIR}
        COMPONENT gl_compat_development)

configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/gl_compatConfig.cmake.in
  ${PROJECT_BINARY_DIR}/gl_compatConfig.cmake
  INSTALL_DESTINATION ${GL_COMPAT_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
# 0.x: a minor release may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/gl_compatConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gl_compatConfig.cmake ${PROJECT_BINARY_DIR}/gl_compatConfigVersion.cmake
        DESTINATION ${GL_COMPAT_INSTALL_CMAKEDIR}
        COMPONENT gl_compat_development)

# pkg-config: written at install time, so that prefix= is the prefix actually installed to
# (`cmake --install --prefix P` overrides the configured one; DESTDIR stays out of the file, as
# packaging wants). Absolute CMAKE_INSTALL_LIBDIR/INCLUDEDIR values are used as they are.
foreach(_d LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${_d}}")
    set(GL_COMPAT_PC_${_d} "${CMAKE_INSTALL_${_d}}")
  else()
    set(GL_COMPAT_PC_${_d} "\${prefix}/${CMAKE_INSTALL_${_d}}")
  endif()
endforeach()
set(GL_COMPAT_PC_PREFIX "@GL_COMPAT_PC_PREFIX@")  # left for the install-time pass below
configure_file(${CMAKE_CURRENT_LIST_DIR}/gl_compat.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/gl_compat.pc.in @ONLY)
set(_gl_compat_pc_dest ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(NOT IS_ABSOLUTE "${_gl_compat_pc_dest}")
  set(_gl_compat_pc_dest "\${CMAKE_INSTALL_PREFIX}/${_gl_compat_pc_dest}")
endif()
install(CODE "
  set(GL_COMPAT_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  configure_file(\"${PROJECT_BINARY_DIR}/pkgconfig/gl_compat.pc.in\"
                 \"${PROJECT_BINARY_DIR}/pkgconfig/gl_compat.pc\" @ONLY)
  file(INSTALL DESTINATION \"${_gl_compat_pc_dest}\" TYPE FILE
       FILES \"${PROJECT_BINARY_DIR}/pkgconfig/gl_compat.pc\")"
  COMPONENT gl_compat_development)

# pkg-config gl_compat_glut: the same two-pass scheme (prefix filled in at install time).
if(TARGET gl_compat_glut)
  file(WRITE ${PROJECT_BINARY_DIR}/pkgconfig/gl_compat_glut.pc.in.in
"# gl_compat_glut.pc — generated by cmake/Install.cmake.
#   cc app.c $(pkg-config --cflags --libs gl_compat_glut)   GLUT program: gl_compat + GLUT + GLEW
prefix=@GL_COMPAT_PC_PREFIX@
libdir=@GL_COMPAT_PC_LIBDIR@
includedir=@GL_COMPAT_PC_INCLUDEDIR@

Name: gl_compat_glut
Description: GLUT 3.7 with the freeglut extras (GLFW window or headless PNG frames) and GLEW, on gl_compat
Version: @PROJECT_VERSION@
Requires: gl_compat
Cflags: -I\${includedir}/gl_compat
Libs: -L\${libdir} -lgl_compat_glut
")
  configure_file(${PROJECT_BINARY_DIR}/pkgconfig/gl_compat_glut.pc.in.in
                 ${PROJECT_BINARY_DIR}/pkgconfig/gl_compat_glut.pc.in @ONLY)
  install(CODE "
    set(GL_COMPAT_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
    configure_file(\"${PROJECT_BINARY_DIR}/pkgconfig/gl_compat_glut.pc.in\"
                   \"${PROJECT_BINARY_DIR}/pkgconfig/gl_compat_glut.pc\" @ONLY)
    file(INSTALL DESTINATION \"${_gl_compat_pc_dest}\" TYPE FILE
         FILES \"${PROJECT_BINARY_DIR}/pkgconfig/gl_compat_glut.pc\")"
    COMPONENT gl_compat_development)
endif()

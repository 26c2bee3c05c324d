/* GL/glew.h — a GLEW front for gl_compat (implemented in src/glut/Glew.cpp, library
 * gl_compat_glut). Every GL entry point is a real function of gl_compat, so there is nothing to
 * load: glewInit returns GLEW_OK, GLEW_VERSION_1_1..1_5 are true (gl_compat is GL 1.5), and each
 * GLEW_ARB_x / GLEW_EXT_x flag and glewIsSupported/glewGetExtension report what
 * glGetString(GL_EXTENSIONS) lists for the context current at glewInit. Include it before
 * <GL/gl.h> as with GLEW (it turns on GL_GLEXT_PROTOTYPES so the extension entry points are
 * declared). C and C++. */
#ifndef __glew_h__
#define __glew_h__
#define __GLEW_H__

#if defined(__gl_h_) && !defined(GL_GLEXT_PROTOTYPES)
#error "gl.h included before glew.h"
#endif
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>

#ifndef GLEWAPI
#if defined(__GNUC__) || defined(__clang__)
#define GLEWAPI extern __attribute__((visibility("default")))
#else
#define GLEWAPI extern
#endif
#endif
#ifndef GLEW_FUN_EXPORT
#define GLEW_FUN_EXPORT GLEWAPI
#endif
#ifndef GLEW_VAR_EXPORT
#define GLEW_VAR_EXPORT GLEWAPI
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define GLEW_OK 0
#define GLEW_NO_ERROR 0
#define GLEW_ERROR_NO_GL_VERSION 1
#define GLEW_ERROR_GL_VERSION_10_ONLY 2
#define GLEW_ERROR_GLX_VERSION_11_ONLY 3
#define GLEW_ERROR_NO_GLX_DISPLAY 4
#define GLEW_VERSION 1
#define GLEW_VERSION_MAJOR 2
#define GLEW_VERSION_MINOR 3
#define GLEW_VERSION_MICRO 4

/* Every extension name GLEW flags are kept for: each has a GLboolean __GLEW_<name>, true after
 * glewInit when glGetString(GL_EXTENSIONS) lists GL_<name>. */
#define GL_COMPAT_GLEW_EXTENSIONS(X)                                                            \
  X(ARB_multitexture) X(ARB_transpose_matrix) X(ARB_texture_cube_map) X(ARB_texture_env_add)    \
  X(ARB_texture_env_combine) X(ARB_texture_env_dot3) X(ARB_texture_env_crossbar)                \
  X(ARB_texture_border_clamp) X(ARB_texture_mirrored_repeat) X(ARB_texture_compression)         \
  X(ARB_texture_non_power_of_two) X(ARB_texture_rectangle) X(ARB_vertex_buffer_object)          \
  X(ARB_imaging) X(ARB_depth_texture) X(ARB_shadow) X(ARB_shadow_ambient) X(ARB_window_pos)     \
  X(ARB_point_parameters) X(ARB_point_sprite) X(ARB_multisample) X(ARB_occlusion_query)         \
  X(ARB_vertex_program) X(ARB_fragment_program) X(ARB_shader_objects) X(ARB_vertex_shader)      \
  X(ARB_fragment_shader) X(ARB_shading_language_100) X(ARB_framebuffer_object)                  \
  X(ARB_pixel_buffer_object) X(ARB_draw_buffers) X(ARB_texture_float)                           \
  X(EXT_texture3D) X(EXT_texture_cube_map) X(EXT_texture_env_add) X(EXT_texture_env_combine)    \
  X(EXT_texture_env_dot3) X(EXT_texture_edge_clamp) X(EXT_texture_filter_anisotropic)           \
  X(EXT_texture_lod_bias) X(EXT_texture_object) X(EXT_texture_rectangle) X(EXT_abgr) X(EXT_bgra) \
  X(EXT_packed_pixels) X(EXT_rescale_normal) X(EXT_separate_specular_color)                     \
  X(EXT_secondary_color) X(EXT_fog_coord) X(EXT_blend_color) X(EXT_blend_minmax)                \
  X(EXT_blend_subtract) X(EXT_blend_func_separate) X(EXT_blend_equation_separate)               \
  X(EXT_compiled_vertex_array) X(EXT_vertex_array) X(EXT_draw_range_elements)                   \
  X(EXT_multi_draw_arrays) X(EXT_stencil_wrap) X(EXT_stencil_two_side) X(EXT_polygon_offset)    \
  X(EXT_copy_texture) X(EXT_subtexture) X(EXT_framebuffer_object) X(EXT_texture_compression_s3tc) \
  X(EXT_point_parameters) X(EXT_shadow_funcs) X(EXT_paletted_texture)                          \
  X(SGIS_generate_mipmap) X(SGIS_texture_lod) X(SGIS_texture_edge_clamp)                        \
  X(SGIS_texture_border_clamp) X(IBM_texture_mirrored_repeat) X(NV_texgen_reflection)           \
  X(NV_blend_square) X(NV_texture_rectangle) X(ATI_texture_env_combine3) X(APPLE_packed_pixels) \
  X(MESA_window_pos)

#define GL_COMPAT_GLEW_DECLARE(name) GLEW_VAR_EXPORT GLboolean __GLEW_##name;
GL_COMPAT_GLEW_EXTENSIONS(GL_COMPAT_GLEW_DECLARE)
#undef GL_COMPAT_GLEW_DECLARE
GLEW_VAR_EXPORT GLboolean __GLEW_VERSION_1_1;
GLEW_VAR_EXPORT GLboolean __GLEW_VERSION_1_2;
GLEW_VAR_EXPORT GLboolean __GLEW_VERSION_1_2_1;
GLEW_VAR_EXPORT GLboolean __GLEW_VERSION_1_3;
GLEW_VAR_EXPORT GLboolean __GLEW_VERSION_1_4;
GLEW_VAR_EXPORT GLboolean __GLEW_VERSION_1_5;
GLEW_VAR_EXPORT GLboolean __GLEW_VERSION_2_0;
GLEW_VAR_EXPORT GLboolean __GLEW_VERSION_2_1;
GLEW_VAR_EXPORT GLboolean __GLEW_VERSION_3_0;
GLEW_VAR_EXPORT GLboolean glewExperimental;

#define GLEW_GET_VAR(x) (x)
#define GLEW_GET_FUN(x) (x)
#define GLEW_VERSION_1_1 GLEW_GET_VAR(__GLEW_VERSION_1_1)
#define GLEW_VERSION_1_2 GLEW_GET_VAR(__GLEW_VERSION_1_2)
#define GLEW_VERSION_1_2_1 GLEW_GET_VAR(__GLEW_VERSION_1_2_1)
#define GLEW_VERSION_1_3 GLEW_GET_VAR(__GLEW_VERSION_1_3)
#define GLEW_VERSION_1_4 GLEW_GET_VAR(__GLEW_VERSION_1_4)
#define GLEW_VERSION_1_5 GLEW_GET_VAR(__GLEW_VERSION_1_5)
#define GLEW_VERSION_2_0 GLEW_GET_VAR(__GLEW_VERSION_2_0)
#define GLEW_VERSION_2_1 GLEW_GET_VAR(__GLEW_VERSION_2_1)
#define GLEW_VERSION_3_0 GLEW_GET_VAR(__GLEW_VERSION_3_0)
#define GLEW_ARB_multitexture GLEW_GET_VAR(__GLEW_ARB_multitexture)
#define GLEW_ARB_transpose_matrix GLEW_GET_VAR(__GLEW_ARB_transpose_matrix)
#define GLEW_ARB_texture_cube_map GLEW_GET_VAR(__GLEW_ARB_texture_cube_map)
#define GLEW_ARB_texture_env_add GLEW_GET_VAR(__GLEW_ARB_texture_env_add)
#define GLEW_ARB_texture_env_combine GLEW_GET_VAR(__GLEW_ARB_texture_env_combine)
#define GLEW_ARB_texture_env_dot3 GLEW_GET_VAR(__GLEW_ARB_texture_env_dot3)
#define GLEW_ARB_texture_env_crossbar GLEW_GET_VAR(__GLEW_ARB_texture_env_crossbar)
#define GLEW_ARB_texture_border_clamp GLEW_GET_VAR(__GLEW_ARB_texture_border_clamp)
#define GLEW_ARB_texture_mirrored_repeat GLEW_GET_VAR(__GLEW_ARB_texture_mirrored_repeat)
#define GLEW_ARB_texture_compression GLEW_GET_VAR(__GLEW_ARB_texture_compression)
#define GLEW_ARB_texture_non_power_of_two GLEW_GET_VAR(__GLEW_ARB_texture_non_power_of_two)
#define GLEW_ARB_texture_rectangle GLEW_GET_VAR(__GLEW_ARB_texture_rectangle)
#define GLEW_ARB_vertex_buffer_object GLEW_GET_VAR(__GLEW_ARB_vertex_buffer_object)
#define GLEW_ARB_imaging GLEW_GET_VAR(__GLEW_ARB_imaging)
#define GLEW_ARB_depth_texture GLEW_GET_VAR(__GLEW_ARB_depth_texture)
#define GLEW_ARB_shadow GLEW_GET_VAR(__GLEW_ARB_shadow)
#define GLEW_ARB_shadow_ambient GLEW_GET_VAR(__GLEW_ARB_shadow_ambient)
#define GLEW_ARB_window_pos GLEW_GET_VAR(__GLEW_ARB_window_pos)
#define GLEW_ARB_point_parameters GLEW_GET_VAR(__GLEW_ARB_point_parameters)
#define GLEW_ARB_point_sprite GLEW_GET_VAR(__GLEW_ARB_point_sprite)
#define GLEW_ARB_multisample GLEW_GET_VAR(__GLEW_ARB_multisample)
#define GLEW_ARB_occlusion_query GLEW_GET_VAR(__GLEW_ARB_occlusion_query)
#define GLEW_ARB_vertex_program GLEW_GET_VAR(__GLEW_ARB_vertex_program)
#define GLEW_ARB_fragment_program GLEW_GET_VAR(__GLEW_ARB_fragment_program)
#define GLEW_ARB_shader_objects GLEW_GET_VAR(__GLEW_ARB_shader_objects)
#define GLEW_ARB_vertex_shader GLEW_GET_VAR(__GLEW_ARB_vertex_shader)
#define GLEW_ARB_fragment_shader GLEW_GET_VAR(__GLEW_ARB_fragment_shader)
#define GLEW_ARB_shading_language_100 GLEW_GET_VAR(__GLEW_ARB_shading_language_100)
#define GLEW_ARB_framebuffer_object GLEW_GET_VAR(__GLEW_ARB_framebuffer_object)
#define GLEW_ARB_pixel_buffer_object GLEW_GET_VAR(__GLEW_ARB_pixel_buffer_object)
#define GLEW_ARB_draw_buffers GLEW_GET_VAR(__GLEW_ARB_draw_buffers)
#define GLEW_ARB_texture_float GLEW_GET_VAR(__GLEW_ARB_texture_float)
#define GLEW_EXT_texture3D GLEW_GET_VAR(__GLEW_EXT_texture3D)
#define GLEW_EXT_texture_cube_map GLEW_GET_VAR(__GLEW_EXT_texture_cube_map)
#define GLEW_EXT_texture_env_add GLEW_GET_VAR(__GLEW_EXT_texture_env_add)
#define GLEW_EXT_texture_env_combine GLEW_GET_VAR(__GLEW_EXT_texture_env_combine)
#define GLEW_EXT_texture_env_dot3 GLEW_GET_VAR(__GLEW_EXT_texture_env_dot3)
#define GLEW_EXT_texture_edge_clamp GLEW_GET_VAR(__GLEW_EXT_texture_edge_clamp)
#define GLEW_EXT_texture_filter_anisotropic GLEW_GET_VAR(__GLEW_EXT_texture_filter_anisotropic)
#define GLEW_EXT_texture_lod_bias GLEW_GET_VAR(__GLEW_EXT_texture_lod_bias)
#define GLEW_EXT_texture_object GLEW_GET_VAR(__GLEW_EXT_texture_object)
#define GLEW_EXT_texture_rectangle GLEW_GET_VAR(__GLEW_EXT_texture_rectangle)
#define GLEW_EXT_abgr GLEW_GET_VAR(__GLEW_EXT_abgr)
#define GLEW_EXT_bgra GLEW_GET_VAR(__GLEW_EXT_bgra)
#define GLEW_EXT_packed_pixels GLEW_GET_VAR(__GLEW_EXT_packed_pixels)
#define GLEW_EXT_rescale_normal GLEW_GET_VAR(__GLEW_EXT_rescale_normal)
#define GLEW_EXT_separate_specular_color GLEW_GET_VAR(__GLEW_EXT_separate_specular_color)
#define GLEW_EXT_secondary_color GLEW_GET_VAR(__GLEW_EXT_secondary_color)
#define GLEW_EXT_fog_coord GLEW_GET_VAR(__GLEW_EXT_fog_coord)
#define GLEW_EXT_blend_color GLEW_GET_VAR(__GLEW_EXT_blend_color)
#define GLEW_EXT_blend_minmax GLEW_GET_VAR(__GLEW_EXT_blend_minmax)
#define GLEW_EXT_blend_subtract GLEW_GET_VAR(__GLEW_EXT_blend_subtract)
#define GLEW_EXT_blend_func_separate GLEW_GET_VAR(__GLEW_EXT_blend_func_separate)
#define GLEW_EXT_blend_equation_separate GLEW_GET_VAR(__GLEW_EXT_blend_equation_separate)
#define GLEW_EXT_compiled_vertex_array GLEW_GET_VAR(__GLEW_EXT_compiled_vertex_array)
#define GLEW_EXT_vertex_array GLEW_GET_VAR(__GLEW_EXT_vertex_array)
#define GLEW_EXT_draw_range_elements GLEW_GET_VAR(__GLEW_EXT_draw_range_elements)
#define GLEW_EXT_multi_draw_arrays GLEW_GET_VAR(__GLEW_EXT_multi_draw_arrays)
#define GLEW_EXT_stencil_wrap GLEW_GET_VAR(__GLEW_EXT_stencil_wrap)
#define GLEW_EXT_stencil_two_side GLEW_GET_VAR(__GLEW_EXT_stencil_two_side)
#define GLEW_EXT_polygon_offset GLEW_GET_VAR(__GLEW_EXT_polygon_offset)
#define GLEW_EXT_copy_texture GLEW_GET_VAR(__GLEW_EXT_copy_texture)
#define GLEW_EXT_subtexture GLEW_GET_VAR(__GLEW_EXT_subtexture)
#define GLEW_EXT_framebuffer_object GLEW_GET_VAR(__GLEW_EXT_framebuffer_object)
#define GLEW_EXT_texture_compression_s3tc GLEW_GET_VAR(__GLEW_EXT_texture_compression_s3tc)
#define GLEW_EXT_point_parameters GLEW_GET_VAR(__GLEW_EXT_point_parameters)
#define GLEW_EXT_shadow_funcs GLEW_GET_VAR(__GLEW_EXT_shadow_funcs)
#define GLEW_EXT_paletted_texture GLEW_GET_VAR(__GLEW_EXT_paletted_texture)
#define GLEW_SGIS_generate_mipmap GLEW_GET_VAR(__GLEW_SGIS_generate_mipmap)
#define GLEW_SGIS_texture_lod GLEW_GET_VAR(__GLEW_SGIS_texture_lod)
#define GLEW_SGIS_texture_edge_clamp GLEW_GET_VAR(__GLEW_SGIS_texture_edge_clamp)
#define GLEW_SGIS_texture_border_clamp GLEW_GET_VAR(__GLEW_SGIS_texture_border_clamp)
#define GLEW_IBM_texture_mirrored_repeat GLEW_GET_VAR(__GLEW_IBM_texture_mirrored_repeat)
#define GLEW_NV_texgen_reflection GLEW_GET_VAR(__GLEW_NV_texgen_reflection)
#define GLEW_NV_blend_square GLEW_GET_VAR(__GLEW_NV_blend_square)
#define GLEW_NV_texture_rectangle GLEW_GET_VAR(__GLEW_NV_texture_rectangle)
#define GLEW_ATI_texture_env_combine3 GLEW_GET_VAR(__GLEW_ATI_texture_env_combine3)
#define GLEW_APPLE_packed_pixels GLEW_GET_VAR(__GLEW_APPLE_packed_pixels)
#define GLEW_MESA_window_pos GLEW_GET_VAR(__GLEW_MESA_window_pos)

/* GLEW_OK always: the entry points are ours and linked, nothing is loaded. */
GLEW_FUN_EXPORT GLenum glewInit(void);
/* Space-separated names, "GL_VERSION_1_4 GL_ARB_multitexture": all of them supported? */
GLEW_FUN_EXPORT GLboolean glewIsSupported(const char* name);
#define glewIsExtensionSupported(x) glewIsSupported(x)
/* One extension name ("GL_ARB_multitexture"), looked up in glGetString(GL_EXTENSIONS). */
GLEW_FUN_EXPORT GLboolean glewGetExtension(const char* name);
GLEW_FUN_EXPORT const GLubyte* glewGetErrorString(GLenum error);
GLEW_FUN_EXPORT const GLubyte* glewGetString(GLenum name);

#ifdef __cplusplus
}
#endif
#endif /* __glew_h__ */

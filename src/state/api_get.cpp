// src/state/api_get.cpp — glGetError, glGetString, glIsEnabled and glGet{Boolean,Integer,
// Float,Double}v (GL 1.5 §6.1). One table of state queries feeds all four glGet* with the
// conversions of §6.1.2.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "eval/EvalState.h"
#include "state/Context.h"
#include "state/SelectFeedback.h"
#include "state/StateQueries.h"
#include "state/dlist/ListBuilder.h"

using namespace gl_compat;

namespace gl_compat {  // state/api_arrays.cpp
bool arrayQuery(Context& ctx, GLenum pname, double* v, int* n, int* kind);
int clientStateEnabled(Context& ctx, GLenum cap);
}  // namespace gl_compat

namespace {

// Normalized: [0,1]/[-1,1] values (§6.1.2). Color: an unclamped lighting colour, read as an
// integer the reference's way, (GLint)(2147483647 * c) truncated with INT_MIN when it overflows
// (probed: GL_LIGHT_MODEL_AMBIENT 2.0 reads INT_MIN).
enum class Kind { Bool, Int, Float, Normalized, Color };

struct GetValue {
  Kind kind = Kind::Int;
  int n = 0;
  double v[16] = {};
  void set(Kind k, std::initializer_list<double> vals) {
    kind = k;
    n = 0;
    for (double d : vals) v[n++] = d;
  }
  void matrix(const Mat4& m, bool transpose) {
    kind = Kind::Float;
    n = 16;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) v[transpose ? r * 4 + c : c * 4 + r] = m[c][r];
  }
};

int colorBits(GLenum fmt, int channel) {  // channel 0..3 = R,G,B,A
  if (fmt == 0x5 /* OSMESA_RGB_565 */) return channel == 1 ? 6 : channel == 3 ? 0 : 5;
  if (fmt == GL_RGB || fmt == 0x4 /* OSMESA_BGR */) return channel == 3 ? 0 : 8;
  return 8;
}

// Fills out with the value of pname; false if pname is not a state this context knows.
bool query(Context& c, GLenum pname, GetValue& out) {
  const GLState& s = c.st;
  const Kind I = Kind::Int, B = Kind::Bool, F = Kind::Float, N = Kind::Normalized;
  switch (pname) {
    case GL_MATRIX_MODE: out.set(I, {double(s.matrixMode)}); return true;
    case GL_MODELVIEW_MATRIX: out.matrix(s.modelview.top(), false); return true;
    case GL_PROJECTION_MATRIX: out.matrix(s.projection.top(), false); return true;
    case GL_TEXTURE_MATRIX: out.matrix(s.texture[s.activeTexture].top(), false); return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX: out.matrix(s.modelview.top(), true); return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX: out.matrix(s.projection.top(), true); return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX: out.matrix(s.texture[s.activeTexture].top(), true); return true;
    case GL_MODELVIEW_STACK_DEPTH: out.set(I, {double(s.modelview.stack.size())}); return true;
    case GL_PROJECTION_STACK_DEPTH: out.set(I, {double(s.projection.stack.size())}); return true;
    case GL_TEXTURE_STACK_DEPTH: out.set(I, {double(s.texture[s.activeTexture].stack.size())}); return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH: out.set(I, {kMaxModelviewDepth}); return true;
    case GL_MAX_PROJECTION_STACK_DEPTH: out.set(I, {kMaxProjectionDepth}); return true;
    case GL_MAX_TEXTURE_STACK_DEPTH: out.set(I, {kMaxTextureDepth}); return true;
    case GL_MAX_ATTRIB_STACK_DEPTH: out.set(I, {kMaxAttribDepth}); return true;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: out.set(I, {kMaxAttribDepth}); return true;
    case GL_ATTRIB_STACK_DEPTH: out.set(I, {double(s.attribStack.size())}); return true;
    case GL_MAX_NAME_STACK_DEPTH: out.set(I, {kMaxNameDepth}); return true;
    case GL_MAX_LIST_NESTING: out.set(I, {kMaxListNesting}); return true;
    case GL_MAX_TEXTURE_UNITS: out.set(I, {kMaxTextureUnits}); return true;
    case GL_MAX_CLIP_PLANES: out.set(I, {kMaxClipPlanes}); return true;
    case GL_MAX_VIEWPORT_DIMS: out.set(I, {kMaxViewportDim, kMaxViewportDim}); return true;
    case GL_SUBPIXEL_BITS: out.set(I, {8}); return true;
    case GL_ACTIVE_TEXTURE: out.set(I, {double(GL_TEXTURE0 + s.activeTexture)}); return true;
    case GL_CLIENT_ACTIVE_TEXTURE: out.set(I, {double(GL_TEXTURE0 + s.tex.clientActive)}); return true;
    // Textures (Tables 6.19-6.21, 6.28; state/TextureState.h). No compressed format is supported.
    case GL_TEXTURE_BINDING_1D: out.set(I, {double(s.tex.units[s.activeTexture].bound[kTex1D]->name)}); return true;
    case GL_TEXTURE_BINDING_2D: out.set(I, {double(s.tex.units[s.activeTexture].bound[kTex2D]->name)}); return true;
    case GL_TEXTURE_BINDING_3D: out.set(I, {double(s.tex.units[s.activeTexture].bound[kTex3D]->name)}); return true;
    case GL_MAX_TEXTURE_SIZE: out.set(I, {kMaxTextureSize}); return true;
    case GL_MAX_3D_TEXTURE_SIZE: out.set(I, {kMax3DTextureSize}); return true;
    case GL_TEXTURE_BINDING_CUBE_MAP: out.set(I, {double(s.tex.units[s.activeTexture].bound[kTexCube]->name)}); return true;
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: out.set(I, {kMaxCubeMapTextureSize}); return true;
    case GL_MAX_TEXTURE_LOD_BIAS: out.set(F, {kMaxTextureLodBias}); return true;
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS: out.set(I, {0}); return true;
    case GL_COMPRESSED_TEXTURE_FORMATS: out.set(I, {}); return true;
    case GL_RED_SCALE: out.set(F, {s.tex.transfer.scale[0]}); return true;
    case GL_GREEN_SCALE: out.set(F, {s.tex.transfer.scale[1]}); return true;
    case GL_BLUE_SCALE: out.set(F, {s.tex.transfer.scale[2]}); return true;
    case GL_ALPHA_SCALE: out.set(F, {s.tex.transfer.scale[3]}); return true;
    case GL_RED_BIAS: out.set(F, {s.tex.transfer.bias[0]}); return true;
    case GL_GREEN_BIAS: out.set(F, {s.tex.transfer.bias[1]}); return true;
    case GL_BLUE_BIAS: out.set(F, {s.tex.transfer.bias[2]}); return true;
    case GL_ALPHA_BIAS: out.set(F, {s.tex.transfer.bias[3]}); return true;
    case GL_DEPTH_SCALE: out.set(F, {s.tex.transfer.depthScale}); return true;
    case GL_DEPTH_BIAS: out.set(F, {s.tex.transfer.depthBias}); return true;
    case GL_VIEWPORT: out.set(I, {double(s.viewport[0]), double(s.viewport[1]), double(s.viewport[2]), double(s.viewport[3])}); return true;
    case GL_DEPTH_RANGE: out.set(N, {s.depthRange[0], s.depthRange[1]}); return true;
    case GL_CULL_FACE_MODE: out.set(I, {double(s.cullFace)}); return true;
    case GL_FRONT_FACE: out.set(I, {double(s.frontFace)}); return true;
    case GL_POLYGON_MODE: out.set(I, {double(s.polygonMode[0]), double(s.polygonMode[1])}); return true;
    case GL_SHADE_MODEL: out.set(I, {double(s.shadeModel)}); return true;
    case GL_DEPTH_FUNC: out.set(I, {double(s.depthFunc)}); return true;
    case GL_DEPTH_WRITEMASK: out.set(B, {double(s.depthMask)}); return true;
    case GL_DEPTH_CLEAR_VALUE: out.set(N, {s.clearDepth}); return true;
    case GL_COLOR_CLEAR_VALUE: out.set(N, {s.clearColor[0], s.clearColor[1], s.clearColor[2], s.clearColor[3]}); return true;
    case GL_ACCUM_CLEAR_VALUE: {
      const float* a = c.accum.clearValue;
      out.set(N, {a[0], a[1], a[2], a[3]});
      return true;
    }
    // The raster position (§2.13, table 6.6): stored floats; colours unclamped, read as integers
    // the reference's way (Kind::Color).
    case GL_CURRENT_RASTER_POSITION: {
      const float* p = c.rasterPos.position;
      out.set(F, {p[0], p[1], p[2], p[3]});
      return true;
    }
    case GL_CURRENT_RASTER_POSITION_VALID: out.set(B, {double(c.rasterPos.valid)}); return true;
    case GL_CURRENT_RASTER_DISTANCE: out.set(F, {c.rasterPos.distance}); return true;
    case GL_CURRENT_RASTER_COLOR: {
      const float* k = c.rasterPos.color;
      out.set(Kind::Color, {k[0], k[1], k[2], k[3]});
      return true;
    }
    case GL_CURRENT_RASTER_TEXTURE_COORDS: {
      const float* t = c.rasterPos.texCoord[s.activeTexture];
      out.set(F, {t[0], t[1], t[2], t[3]});
      return true;
    }
    case GL_STENCIL_CLEAR_VALUE: out.set(I, {double(s.clearStencil)}); return true;
    case GL_SCISSOR_BOX: out.set(I, {double(s.scissor[0]), double(s.scissor[1]), double(s.scissor[2]), double(s.scissor[3])}); return true;
    case GL_COLOR_WRITEMASK: out.set(B, {double(s.colorMask[0]), double(s.colorMask[1]), double(s.colorMask[2]), double(s.colorMask[3])}); return true;
    case GL_DRAW_BUFFER: out.set(I, {double(s.drawBuffer)}); return true;
    case GL_READ_BUFFER: out.set(I, {double(s.readBuffer)}); return true;
    case GL_DOUBLEBUFFER: out.set(B, {0}); return true;
    case GL_STEREO: out.set(B, {0}); return true;
    case GL_RGBA_MODE: out.set(B, {1}); return true;
    case GL_INDEX_MODE: out.set(B, {0}); return true;
    case GL_AUX_BUFFERS: out.set(I, {0}); return true;
    case GL_RED_BITS: out.set(I, {double(colorBits(c.osmesaFormat, 0))}); return true;
    case GL_GREEN_BITS: out.set(I, {double(colorBits(c.osmesaFormat, 1))}); return true;
    case GL_BLUE_BITS: out.set(I, {double(colorBits(c.osmesaFormat, 2))}); return true;
    case GL_ALPHA_BITS: out.set(I, {double(colorBits(c.osmesaFormat, 3))}); return true;
    case GL_INDEX_BITS: out.set(I, {0}); return true;
    case GL_DEPTH_BITS: out.set(I, {double(c.fb.depthBits)}); return true;
    case GL_STENCIL_BITS: out.set(I, {double(c.fb.stencilBits)}); return true;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS:
      out.set(I, {double(c.fb.accumBits)}); return true;
    case GL_SAMPLE_BUFFERS: out.set(I, {0}); return true;
    case GL_SAMPLES: out.set(I, {0}); return true;
    case GL_SAMPLE_COVERAGE_VALUE: out.set(F, {s.sampleCoverageValue}); return true;
    case GL_SAMPLE_COVERAGE_INVERT: out.set(B, {double(s.sampleCoverageInvert)}); return true;
    case GL_CURRENT_COLOR: out.set(N, {s.current.color.r, s.current.color.g, s.current.color.b, s.current.color.a}); return true;
    case GL_CURRENT_NORMAL: out.set(N, {s.current.normal[0], s.current.normal[1], s.current.normal[2]}); return true;
    case GL_CURRENT_TEXTURE_COORDS: {
      const Vec4& t = s.current.texCoord[s.activeTexture];
      out.set(F, {t.x, t.y, t.z, t.w});
      return true;
    }
    case GL_EDGE_FLAG: out.set(B, {double(s.current.edgeFlag)}); return true;
    case GL_CURRENT_SECONDARY_COLOR: {
      const Vec4& c = s.current.secondaryColor;
      out.set(N, {c.r, c.g, c.b, c.a});
      return true;
    }
    case GL_CURRENT_FOG_COORD: out.set(F, {s.current.fogCoord}); return true;
    // Fog (table 6.16; state in GLState.h FogState)
    case GL_FOG_MODE: out.set(I, {double(s.fog.mode)}); return true;
    case GL_FOG_DENSITY: out.set(F, {s.fog.density}); return true;
    case GL_FOG_START: out.set(F, {s.fog.start}); return true;
    case GL_FOG_END: out.set(F, {s.fog.end}); return true;
    case GL_FOG_INDEX: out.set(F, {s.fog.index}); return true;
    case GL_FOG_COLOR: out.set(N, {s.fog.color[0], s.fog.color[1], s.fog.color[2], s.fog.color[3]}); return true;
    case GL_FOG_COORD_SRC: out.set(I, {double(s.fog.coordSrc)}); return true;
    // Per-fragment operations (table 6.17)
    case GL_ALPHA_TEST_FUNC: out.set(I, {double(s.alphaFunc)}); return true;
    case GL_ALPHA_TEST_REF: out.set(N, {s.alphaRef}); return true;
    case GL_STENCIL_FUNC: out.set(I, {double(s.stencil.func)}); return true;
    // The masks read back as stored, as signed integers (~0 reads -1); the reference clamps
    // to [0, 2^s - 1] (s = STENCIL_BITS) (§4.1.5; Mesa _mesa_get_stencil_ref).
    case GL_STENCIL_VALUE_MASK: out.set(I, {double(GLint(s.stencil.valueMask))}); return true;
    case GL_STENCIL_WRITEMASK: out.set(I, {double(GLint(s.stencil.writeMask))}); return true;
    case GL_STENCIL_REF:
      out.set(I, {double(std::clamp(s.stencil.ref, 0, (1 << c.fb.stencilBits) - 1))});
      return true;
    case GL_STENCIL_FAIL: out.set(I, {double(s.stencil.fail)}); return true;
    case GL_STENCIL_PASS_DEPTH_FAIL: out.set(I, {double(s.stencil.zfail)}); return true;
    case GL_STENCIL_PASS_DEPTH_PASS: out.set(I, {double(s.stencil.zpass)}); return true;
    case GL_BLEND_SRC: case GL_BLEND_SRC_RGB: out.set(I, {double(s.blend.srcRGB)}); return true;
    case GL_BLEND_DST: case GL_BLEND_DST_RGB: out.set(I, {double(s.blend.dstRGB)}); return true;
    case GL_BLEND_SRC_ALPHA: out.set(I, {double(s.blend.srcA)}); return true;
    case GL_BLEND_DST_ALPHA: out.set(I, {double(s.blend.dstA)}); return true;
    case GL_BLEND_EQUATION: out.set(I, {double(s.blend.equation)}); return true;
    case GL_BLEND_COLOR: out.set(N, {s.blend.color[0], s.blend.color[1], s.blend.color[2], s.blend.color[3]}); return true;
    case GL_LOGIC_OP_MODE: out.set(I, {double(s.logicOp)}); return true;
    // Lighting (Table 6.10; state/LightingState.h)
    case GL_LIGHT_MODEL_AMBIENT: {
      const Vec4& a = s.light.modelAmbient;
      out.set(Kind::Color, {a.r, a.g, a.b, a.a});
      return true;
    }
    case GL_LIGHT_MODEL_LOCAL_VIEWER: out.set(B, {double(s.light.localViewer)}); return true;
    case GL_LIGHT_MODEL_TWO_SIDE: out.set(B, {double(s.light.twoSide)}); return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL: out.set(I, {double(s.light.colorControl)}); return true;
    case GL_COLOR_MATERIAL_FACE: out.set(I, {double(s.light.colorMaterialFace)}); return true;
    case GL_COLOR_MATERIAL_PARAMETER: out.set(I, {double(s.light.colorMaterialMode)}); return true;
    case GL_MAX_LIGHTS: out.set(I, {kMaxLights}); return true;
    case GL_PERSPECTIVE_CORRECTION_HINT: out.set(I, {double(s.hintPerspective)}); return true;
    case GL_POINT_SMOOTH_HINT: out.set(I, {double(s.hintPointSmooth)}); return true;
    case GL_LINE_SMOOTH_HINT: out.set(I, {double(s.hintLineSmooth)}); return true;
    case GL_POLYGON_SMOOTH_HINT: out.set(I, {double(s.hintPolygonSmooth)}); return true;
    case GL_FOG_HINT: out.set(I, {double(s.hintFog)}); return true;
    case GL_GENERATE_MIPMAP_HINT: out.set(I, {double(s.hintGenerateMipmap)}); return true;
    case GL_TEXTURE_COMPRESSION_HINT: out.set(I, {double(s.hintTextureCompression)}); return true;
    case GL_PACK_SWAP_BYTES: out.set(B, {double(s.pack.swapBytes)}); return true;
    case GL_PACK_LSB_FIRST: out.set(B, {double(s.pack.lsbFirst)}); return true;
    case GL_PACK_ROW_LENGTH: out.set(I, {double(s.pack.rowLength)}); return true;
    case GL_PACK_SKIP_ROWS: out.set(I, {double(s.pack.skipRows)}); return true;
    case GL_PACK_SKIP_PIXELS: out.set(I, {double(s.pack.skipPixels)}); return true;
    case GL_PACK_ALIGNMENT: out.set(I, {double(s.pack.alignment)}); return true;
    case GL_PACK_IMAGE_HEIGHT: out.set(I, {double(s.pack.imageHeight)}); return true;
    case GL_PACK_SKIP_IMAGES: out.set(I, {double(s.pack.skipImages)}); return true;
    case GL_UNPACK_SWAP_BYTES: out.set(B, {double(s.unpack.swapBytes)}); return true;
    case GL_UNPACK_LSB_FIRST: out.set(B, {double(s.unpack.lsbFirst)}); return true;
    case GL_UNPACK_ROW_LENGTH: out.set(I, {double(s.unpack.rowLength)}); return true;
    case GL_UNPACK_SKIP_ROWS: out.set(I, {double(s.unpack.skipRows)}); return true;
    case GL_UNPACK_SKIP_PIXELS: out.set(I, {double(s.unpack.skipPixels)}); return true;
    case GL_UNPACK_ALIGNMENT: out.set(I, {double(s.unpack.alignment)}); return true;
    case GL_UNPACK_IMAGE_HEIGHT: out.set(I, {double(s.unpack.imageHeight)}); return true;
    case GL_UNPACK_SKIP_IMAGES: out.set(I, {double(s.unpack.skipImages)}); return true;
    default: break;
  }
  // Every capability is also a query (§6.1.1).
  if (pname >= GL_CLIP_PLANE0 && pname < GL_CLIP_PLANE0 + kMaxClipPlanes) {
    out.set(B, {double((s.clipPlaneEnabled >> (pname - GL_CLIP_PLANE0)) & 1u)});
    return true;
  }
  if (pname >= GL_TEXTURE_GEN_S && pname <= GL_TEXTURE_GEN_Q) {  // active unit (§2.10.4)
    out.set(B, {double((s.tex.units[s.activeTexture].texGen.enabled >> (pname - GL_TEXTURE_GEN_S)) & 1u)});
    return true;
  }
  uint32_t dirty;
  if (GLboolean* flag = capabilityFlag(c, pname, &dirty)) {
    out.set(B, {double(*flag)});
    return true;
  }
  // Vertex arrays and buffer objects (tables 6.6-6.8, 6.40).
  if (int n, kind; arrayQuery(c, pname, out.v, &n, &kind)) {
    out.kind = kind ? B : I;
    out.n = n;
    return true;
  }
  // Evaluator grids and limits (src/eval/EvalState.h): kind 1 Bool, 2 Float, else Int.
  if (int n, kind; evalQuery(c, pname, out.v, &n, &kind)) {
    out.kind = kind == 1 ? B : kind == 2 ? F : I;
    out.n = n;
    return true;
  }
  // Lines, points, polygon offset (state/LinePointState.h): kind 1 Bool, 2 Float, else Int.
  if (int n, kind; linePointQuery(c, pname, out.v, &n, &kind)) {
    out.kind = kind == 1 ? B : kind == 2 ? F : I;
    out.n = n;
    return true;
  }
  // Pixel zoom, maps and MAP_COLOR ... (state/PixelMapState.h): kind 1 Bool, 2 Float, else Int.
  if (int n, kind; pixelModeQuery(c, pname, out.v, &n, &kind)) {
    out.kind = kind == 1 ? B : kind == 2 ? F : I;
    out.n = n;
    return true;
  }
  // Selection and feedback (state/SelectFeedback.h).
  if (double d; selectFeedbackQuery(c, pname, &d)) {
    out.set(I, {d});
    return true;
  }
  // Display lists (LIST_INDEX, LIST_MODE, LIST_BASE, MAX_LIST_NESTING).
  if (double d; listStateQuery(c, pname, &d)) {
    out.set(I, {d});
    return true;
  }
  return false;
}

bool fetch(GLenum pname, GetValue& v) {
  Context* ctx = Context::current();
  if (!ctx) return false;
  if (ctx->insideBeginEnd()) {
    ctx->recordError(GL_INVALID_OPERATION);
    return false;
  }
  if (!query(*ctx, pname, v)) {
    if (missingCapabilityName(pname)) {
      v.set(Kind::Bool, {0});  // an unimplemented feature reads back as disabled
      return true;
    }
    ctx->recordError(GL_INVALID_ENUM);
    return false;
  }
  return true;
}

// The extensions that work, each declared in GL/glext.h or gl.h (tools/glspec.py), every entry
// point resolvable (ExtensionsTest checks both). Left out: ARB_imaging (colour tables,
// convolution, histogram missing), ARB_multisample (no multisample buffers), EXT_abgr,
// EXT_texture_filter_anisotropic, and EXT_polygon_offset, EXT_texture_object and
// EXT_vertex_array, whose EXT entry points have their own semantics and are missing.
constexpr char kExtensions[] =
    "GL_ARB_depth_texture GL_ARB_multitexture GL_ARB_occlusion_query GL_ARB_point_parameters "
    "GL_ARB_point_sprite GL_ARB_shadow GL_ARB_texture_border_clamp GL_ARB_texture_compression "
    "GL_ARB_texture_cube_map GL_ARB_texture_env_add GL_ARB_texture_env_combine "
    "GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 GL_ARB_texture_mirrored_repeat "
    "GL_ARB_texture_non_power_of_two GL_ARB_transpose_matrix GL_ARB_vertex_buffer_object "
    "GL_ARB_window_pos "
    "GL_EXT_bgra GL_EXT_blend_color GL_EXT_blend_func_separate GL_EXT_blend_minmax "
    "GL_EXT_blend_subtract GL_EXT_compiled_vertex_array GL_EXT_copy_texture "
    "GL_EXT_draw_range_elements GL_EXT_fog_coord GL_EXT_multi_draw_arrays GL_EXT_packed_pixels "
    "GL_EXT_point_parameters GL_EXT_rescale_normal GL_EXT_secondary_color "
    "GL_EXT_separate_specular_color GL_EXT_shadow_funcs GL_EXT_stencil_wrap GL_EXT_subtexture "
    "GL_EXT_texture GL_EXT_texture3D GL_EXT_texture_cube_map GL_EXT_texture_edge_clamp "
    "GL_EXT_texture_env_add GL_EXT_texture_env_combine GL_EXT_texture_env_dot3 "
    "GL_EXT_texture_lod_bias "
    "GL_IBM_texture_mirrored_repeat GL_NV_blend_square GL_NV_texgen_reflection "
    "GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp GL_SGIS_texture_lod";

}  // namespace

extern "C" {

GLAPI GLenum GLAPIENTRY glGetError(void) {
  Context* ctx = Context::current();
  if (!ctx) return GL_NO_ERROR;
  if (ctx->insideBeginEnd()) {  // §2.6.3: glGetError is not allowed between Begin and End
    ctx->recordError(GL_INVALID_OPERATION);
    return 0;
  }
  const GLenum e = ctx->error;
  ctx->error = GL_NO_ERROR;
  return e;
}

GLAPI const GLubyte* GLAPIENTRY glGetString(GLenum name) {
  GLC_CONTEXT_OR_RETURN(nullptr);
  GLC_OUTSIDE_BEGIN_END(nullptr);
  // VERSION names the highest GL version whose features all work (docs/coverage.md lists the
  // gaps); it starts with major.minor because GLU and legacy programs parse it with strtod.
  // EXTENSIONS lists only extensions that work.
  switch (name) {
    case GL_VENDOR: return reinterpret_cast<const GLubyte*>("gl_compat");
    case GL_RENDERER:
      return reinterpret_cast<const GLubyte*>(ctx->profile == GL_COMPAT_PROFILE_LLVMPIPE
                                                  ? "gl_compat software rasterizer (llvmpipe profile)"
                                                  : "gl_compat software rasterizer (exact profile)");
    case GL_VERSION: return reinterpret_cast<const GLubyte*>("1.5 gl_compat 0.1.0");
    case GL_EXTENSIONS: return reinterpret_cast<const GLubyte*>(kExtensions);
    default: ctx->recordError(GL_INVALID_ENUM); return nullptr;
  }
}

GLAPI GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
  GLC_CONTEXT_OR_RETURN(GL_FALSE);
  GLC_OUTSIDE_BEGIN_END(GL_FALSE);
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes)
    return (ctx->st.clipPlaneEnabled >> (cap - GL_CLIP_PLANE0)) & 1u ? GL_TRUE : GL_FALSE;
  if (cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q)
    return (ctx->st.tex.units[ctx->st.activeTexture].texGen.enabled >> (cap - GL_TEXTURE_GEN_S)) & 1u ? GL_TRUE : GL_FALSE;
  if (const int t = textureTargetBit(cap); t >= 0)
    return (ctx->st.tex.units[ctx->st.activeTexture].enabled >> t) & 1u ? GL_TRUE : GL_FALSE;
  uint32_t dirty;
  if (GLboolean* flag = capabilityFlag(*ctx, cap, &dirty)) return *flag;
  if (const int e = clientStateEnabled(*ctx, cap); e >= 0) return e ? GL_TRUE : GL_FALSE;
  if (missingCapabilityName(cap)) return GL_FALSE;
  ctx->recordError(GL_INVALID_ENUM);
  return GL_FALSE;
}

GLAPI void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
  GetValue v;
  if (!params || !fetch(pname, v)) return;
  for (int i = 0; i < v.n; ++i) params[i] = v.v[i] != 0.0 ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  GetValue v;
  if (!params || !fetch(pname, v)) return;
  for (int i = 0; i < v.n; ++i) {
    if (v.kind == Kind::Normalized) {
      // §6.1.2 maps [-1,1] linearly onto the integer range; the reference truncates
      // 2147483647 * v, so 0 reads 0 and 1 reads 2147483647.
      params[i] = GLint(std::clamp(std::trunc(2147483647.0 * v.v[i]), -2147483647.0, 2147483647.0));
    } else if (v.kind == Kind::Color) {
      const double c = 2147483647.0 * double(float(v.v[i]));
      params[i] = (c > -2147483649.0 && c < 2147483648.0) ? GLint(c) : GLint(-2147483647 - 1);
    } else if (v.kind == Kind::Float) {
      params[i] = GLint(std::clamp(std::round(v.v[i]), -2147483648.0, 2147483647.0));
    } else {
      params[i] = GLint(v.v[i]);
    }
  }
}

GLAPI void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
  GetValue v;
  if (!params || !fetch(pname, v)) return;
  for (int i = 0; i < v.n; ++i) params[i] = float(v.v[i]);
}

GLAPI void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
  GetValue v;
  if (!params || !fetch(pname, v)) return;
  for (int i = 0; i < v.n; ++i) params[i] = v.v[i];
}

}  // extern "C"

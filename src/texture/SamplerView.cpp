// src/texture/SamplerView.cpp — buildSamplerView: completeness (SPEC_NOTES 3.5), the level views
// of the complete chain, wrap/filter enums, the LOD parameters of the profile (SPEC_NOTES 3.1,
// 7.1) and the choice of the sampler instance (SampleTable.h), all once per validation.
#include "texture/SamplerView.h"

#include <algorithm>
#include <cmath>

#include "raster/SimdLevel.h"
#include "texture/SampleTable.h"

namespace gl_compat {

namespace {

Wrap toWrap(GLenum e) {
  switch (e) {
    case GL_CLAMP: return Wrap::Clamp;
    case GL_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
    case GL_CLAMP_TO_BORDER: return Wrap::ClampToBorder;
    case GL_MIRRORED_REPEAT: return Wrap::MirroredRepeat;
    default: return Wrap::Repeat;
  }
}

Filter toFilter(GLenum e) {
  switch (e) {
    case GL_NEAREST: return Filter::Nearest;
    case GL_LINEAR: return Filter::Linear;
    case GL_NEAREST_MIPMAP_NEAREST: return Filter::NearestMipmapNearest;
    case GL_LINEAR_MIPMAP_NEAREST: return Filter::LinearMipmapNearest;
    case GL_NEAREST_MIPMAP_LINEAR: return Filter::NearestMipmapLinear;
    default: return Filter::LinearMipmapLinear;
  }
}

float clamp01(float x) { return x >= 0.0f ? (x <= 1.0f ? x : 1.0f) : 0.0f; }  // NaN → 0

// The image's extent along the view's dims (1D: h = d = 1; 2D: d = 1).
void extent(const TexImage& img, int dims, int& w, int& h, int& d) {
  w = img.width;
  h = dims >= 2 ? img.height : 1;
  d = dims >= 3 ? img.depth : 1;
}

// TEXTURE_BORDER_COLOR as the base format reads it (Table 3.15 applied to the border colour,
// then Table 3.23): L = R, I = R, ALPHA keeps A (SPEC_NOTES 2; sampling uses it for border
// texels, SPEC_NOTES 3.3).
void expandBorder(GLenum base, const float (&in)[4], float (&out)[4]) {
  const float r = clamp01(in[0]), g = clamp01(in[1]), b = clamp01(in[2]), a = clamp01(in[3]);
  switch (base) {
    case GL_ALPHA: out[0] = out[1] = out[2] = 0.0f, out[3] = a; break;
    case GL_LUMINANCE: out[0] = out[1] = out[2] = r, out[3] = 1.0f; break;
    case GL_LUMINANCE_ALPHA: out[0] = out[1] = out[2] = r, out[3] = a; break;
    case GL_INTENSITY: out[0] = out[1] = out[2] = out[3] = r; break;
    case GL_RGB: out[0] = r, out[1] = g, out[2] = b, out[3] = 1.0f; break;
    default: out[0] = r, out[1] = g, out[2] = b, out[3] = a; break;  // RGBA; depth uses out[0]
  }
}

}  // namespace

namespace sample {

SampleQuadFn selectSampleFn(const SamplerView& v) {
  if (v.cube) {
    // The reference filters cube maps in 8 bits unless a mip filter's per-pixel λ meets
    // differing min and mag filters (probed: the GL default NEAREST_MIPMAP_LINEAR / LINEAR runs
    // the float path on a mipmapped cube map, while the same filters on a 2D texture run 8 bits).
    if (!v.llvmpipe) return sampleFnCube(Arith::Exact);
    const bool minLinear = v.minFilter == Filter::Linear || v.minFilter == Filter::LinearMipmapNearest ||
                           v.minFilter == Filter::LinearMipmapLinear;
    const bool aos = !v.mipmapped || minLinear == (v.magFilter == Filter::Linear);
    return sampleFnCube(aos ? Arith::LlvmAos : Arith::LlvmFloat);
  }
  if (v.depth) return sampleFnDepth(v.dims, v.llvmpipe);
  // The reference filters in 8 bits only for unorm8-fitting formats (all our colour storage,
  // reduced-precision ones included: util_format_fits_8unorm), REPEAT / CLAMP_TO_EDGE on every
  // axis and no compare (SPEC_NOTES 7.6).
  bool simpleWraps = true;
  for (int k = 0; k < v.dims; ++k)
    simpleWraps = simpleWraps && (v.wrap[k] == Wrap::Repeat || v.wrap[k] == Wrap::ClampToEdge);
  const Arith a = !v.llvmpipe ? Arith::Exact : (simpleWraps ? Arith::LlvmAos : Arith::LlvmFloat);
  if (v.dims != 2) return sampleFn1D3D(v.dims, v.minFilter, v.magFilter, a);
  WrapClass wc = WrapClass::Generic;
  if (v.wrap[0] == Wrap::Repeat && v.wrap[1] == Wrap::Repeat) wc = WrapClass::Repeat;
  else if (v.wrap[0] == Wrap::ClampToEdge && v.wrap[1] == Wrap::ClampToEdge) wc = WrapClass::Edge;
  if (wc != WrapClass::Generic && simdAllows(SimdLevel::Avx2)) return sampleFn2DAvx2(v.minFilter, v.magFilter, wc, a);
  return sampleFn2D(v.minFilter, v.magFilter, wc, a);
}

}  // namespace sample

namespace {

// The complete chain base..q of one face (SPEC_NOTES 3.5): the level views of levels base..q
// into `levels`, q into *q; false when the face is incomplete for the view's filters.
bool faceChain(const TextureObject& tex, int face, const SamplerView& v, int levelsStored, LevelView* levels, int* qOut) {
  const SamplerParams& sp = tex.sampler;
  // Base level: it must exist with a non-zero size.
  const int base = sp.baseLevel;
  if (base < 0 || base >= levelsStored) return false;
  const TexImage& b = tex.image(face, base);
  int bw, bh, bd;
  extent(b, v.dims, bw, bh, bd);
  if (!b.defined() || bw <= 0 || bh <= 0 || bd <= 0) return false;
  const bool isDepth = b.fmt.isDepth();
  if (isDepth ? b.depthTexels.size() < size_t(bw) * bh * bd : b.texels.size() < size_t(bw) * bh * bd * 4)
    return false;
  // The chain base..q when the min filter reads mipmaps: p = floor(log2(max size)) + base,
  // q = min(p, MAX_LEVEL); every level present with size max(1, dim >> (i − base)) and the
  // base's internal format. MAX_LEVEL < BASE_LEVEL is mipmap-incomplete (as Mesa's
  // _mesa_test_texobj_completeness: it leaves NEAREST / LINEAR sampling of the base working).
  int q = base;
  if (v.mipmapped) {
    if (sp.maxLevel < base) return false;
    int p = base, m = std::max(bw, std::max(bh, bd));
    while (m > 1) m >>= 1, ++p;
    q = std::min(p, sp.maxLevel);
    q = std::min(q, levelsStored - 1);
    for (int i = base + 1; i <= q; ++i) {
      const TexImage& img = tex.image(face, i);
      int w, h, d;
      extent(img, v.dims, w, h, d);
      const int s = i - base;
      if (!img.defined() || w != std::max(1, bw >> s) || h != std::max(1, bh >> s) || d != std::max(1, bd >> s) ||
          img.internalFormat != b.internalFormat || img.fmt.base != b.fmt.base)
        return false;
      if (isDepth ? img.depthTexels.size() < size_t(w) * h * d : img.texels.size() < size_t(w) * h * d * 4)
        return false;
    }
  }
  for (int i = base; i <= q; ++i) {
    const TexImage& img = tex.image(face, i);
    LevelView& L = levels[i];
    extent(img, v.dims, L.w, L.h, L.d);
    L.texels = isDepth ? nullptr : img.texels.data();
    L.depth = isDepth ? img.depthTexels.data() : nullptr;
  }
  *qOut = q;
  return true;
}

// Cube completeness (GL 1.5 §3.8.10): the six base images square, of one size and one internal
// format. (Each face's own chain is checked by faceChain.)
bool cubeComplete(const TextureObject& tex) {
  const TexImage& f0 = tex.image(0, tex.sampler.baseLevel);
  if (f0.width != f0.height) return false;
  for (int f = 1; f < kCubeFaces; ++f) {
    const TexImage& img = tex.image(f, tex.sampler.baseLevel);
    if (img.width != f0.width || img.height != f0.height || img.internalFormat != f0.internalFormat ||
        img.fmt.base != f0.fmt.base)
      return false;
  }
  return true;
}

}  // namespace

bool buildSamplerView(const TextureObject& tex, float unitLodBias, bool llvmpipe, bool yDown, SamplerView* out) {
  if (!out) return false;
  SamplerView v;
  switch (tex.target) {
    case kTex1D: v.dims = 1; break;
    case kTex2D: v.dims = 2; break;
    case kTex3D: v.dims = 3; break;
    case kTexCube: v.dims = 2, v.cube = true; break;
    default: return false;
  }
  // A cube map holds six faces of levels (TextureObject::setTarget); an object without them is
  // incomplete, never read past its storage.
  if (v.cube && tex.levels.size() < size_t(kCubeFaces) * kMaxTextureLevels) return false;
  const SamplerParams& sp = tex.sampler;
  const int maxLevels = v.dims == 3 ? kMax3DTextureLevels : kMaxTextureLevels;
  const int levelsStored = std::min<int>(maxLevels, int(tex.levels.size()));
  v.minFilter = toFilter(sp.minFilter);
  v.magFilter = sp.magFilter == GL_NEAREST ? Filter::Nearest : Filter::Linear;
  v.mipmapped = v.minFilter >= Filter::NearestMipmapNearest;
  v.llvmpipe = llvmpipe;
  v.yDown = yDown;

  const int base = sp.baseLevel;
  int q = base;
  if (v.cube) {
    for (int f = 0; f < kCubeFaces; ++f)
      if (!faceChain(tex, f, v, levelsStored, v.faceLevel[f], &q)) return false;
    if (!cubeComplete(tex)) return false;
    for (int i = base; i <= q; ++i) v.level[i] = v.faceLevel[0][i];
  } else if (!faceChain(tex, 0, v, levelsStored, v.level, &q)) {
    return false;
  }
  const TexImage& b = tex.image(0, base);
  const bool isDepth = b.fmt.isDepth();
  if (v.cube && isDepth) return false;  // depth cube maps are GL 3; GL 1.4 depth textures are 1D/2D
  // Measured on Mesa 22.3.6 (llvmpipe): MAX_LEVEL < BASE_LEVEL with MIN = LINEAR (or NEAREST)
  // leaves the unit enabled and samples (0, 0, 0, 0) everywhere (a sampler view whose last level
  // precedes its first); with a mipmap filter the unit is off. The spec only needs the base level
  // there, which the exact profile samples.
  const bool zeroView = !v.mipmapped && sp.maxLevel < base && llvmpipe;
  v.baseLevel = base;
  v.maxLevel = q;

  for (int k = 0; k < 3; ++k) v.wrap[k] = toWrap(k == 0 ? sp.wrapS : (k == 1 ? sp.wrapT : sp.wrapR));
  if (v.cube && llvmpipe) {
    // The reference clamps cube faces to their edges whatever WRAP_S / WRAP_T say (probed: REPEAT,
    // CLAMP, CLAMP_TO_BORDER and MIRRORED_REPEAT give CLAMP_TO_EDGE's bytes), and drops the mip
    // filter of a one-level chain (its sampler view has last_level = first_level).
    v.wrap[0] = v.wrap[1] = Wrap::ClampToEdge;
    if (v.mipmapped && q == base) {
      v.minFilter = (v.minFilter == Filter::LinearMipmapNearest || v.minFilter == Filter::LinearMipmapLinear)
                        ? Filter::Linear
                        : Filter::Nearest;
      v.mipmapped = false;
    }
  }
  v.needsLod = v.mipmapped || (v.minFilter == Filter::Linear) != (v.magFilter == Filter::Linear);

  // Depth textures (GL 1.4 §3.8.14): the texel is D, compared against r with COMPARE_R_TO_TEXTURE,
  // and returned as DEPTH_TEXTURE_MODE says.
  v.depth = isDepth;
  if (isDepth) {
    v.compare = sp.compareMode == GL_COMPARE_R_TO_TEXTURE;
    v.compareFunc = sp.compareFunc;
    v.depthMode = (sp.depthTextureMode == GL_INTENSITY || sp.depthTextureMode == GL_ALPHA) ? sp.depthTextureMode
                                                                                           : GL_LUMINANCE;
    v.baseFormat = v.depthMode;
  } else {
    v.baseFormat = b.fmt.base;
  }
  expandBorder(isDepth ? GL_RGBA : v.baseFormat, sp.borderColor, v.border);

  // LOD parameters (SPEC_NOTES 3.1): bias = clamp(object + unit, ±MAX_TEXTURE_LOD_BIAS). The
  // llvmpipe profile does what st/mesa hands llvmpipe (SPEC_NOTES 7.1, st_convert_sampler): the
  // bias clamped to ±16 and rounded to 1/256, MIN_LOD raised to ≥ 0, and MIN > MAX swapped.
  float bias = sp.lodBias + unitLodBias;
  if (!(bias == bias)) bias = 0.0f;
  bias = std::clamp(bias, -kMaxTextureLodBias, kMaxTextureLodBias);
  float minLod = sp.minLod == sp.minLod ? sp.minLod : -1000.0f;
  float maxLod = sp.maxLod == sp.maxLod ? sp.maxLod : 1000.0f;
  if (llvmpipe) {
    bias = std::round(bias * 256.0f) / 256.0f;
    minLod = std::max(minLod, 0.0f);
    if (maxLod < minLod) std::swap(minLod, maxLod);
  }
  v.bias = bias;
  v.minLod = minLod;
  v.maxLod = maxLod;
  // llvmpipe applies no bias, MIN_LOD or MAX_LOD when they cannot matter (bias 0, min_lod 0 after
  // st's raise, max_lod at least PIPE_MAX_TEXTURE_LEVELS = 16) and then picks a nearest mip level
  // by an integer log2 that rounds ties up (probed, SampleLod.h). The MAX_LOD threshold is read
  // from Mesa, not probed.
  v.nearestTiesUp = llvmpipe && bias == 0.0f && minLod == 0.0f && maxLod >= 16.0f;

  v.sample = zeroView ? &sample::sampleQuadZero : sample::selectSampleFn(v);
  *out = v;
  return true;
}

}  // namespace gl_compat

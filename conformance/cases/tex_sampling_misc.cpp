// conformance/cases/tex_sampling_misc.cpp — sampler cases beyond the cross: border colours and
// GL_CLAMP's border blend (tag border), non-power-of-two sizes (npot), depth textures and shadow
// comparison (depth-texture), 1D and 3D textures, mixed and huge wrap coordinates (tex-filter,
// tex-wrap). SPEC_NOTES 0, 3.2, 3.3; GL 1.4 §3.8.14.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "tex_sampling_util.h"

namespace {

void setup(int w, int h, GLenum env = GL_MODULATE) {
  conf::pixelOrtho(w, h);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(env));
  glColor4f(0.9f, 0.85f, 0.8f, 0.9f);
}

void border(float r, float g, float b, float a, GLenum target = GL_TEXTURE_2D) {
  const float c[4] = {r, g, b, a};
  glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, c);
}

GLuint newTexture() {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  return t;
}

// A w x h depth texture whose depth ramps from 0.1 to 0.9 over x and bumps with y.
void uploadDepth(int w, int h, GLenum internalFormat = GL_DEPTH_COMPONENT24) {
  std::vector<float> d(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) d[std::size_t(y) * w + x] = 0.1f + 0.8f * float(x) / float(w - 1) - 0.05f * float((x + y) % 3);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat), w, h, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
}

}  // namespace

// ---- border ----

// GL_CLAMP with LINEAR blends half the border colour in at s, t ≤ 0 and ≥ 1 (SPEC_NOTES 0), on
// four base formats (the border is read through the base format: L = R, I = R, A = A).
CONF_CASE(tex_sampling_border_clamp_formats, "border tex-wrap", 128, 128) {
  setup(128, 128, GL_REPLACE);
  const GLenum fmt[4] = {GL_LUMINANCE, GL_INTENSITY, GL_RGB, GL_LUMINANCE_ALPHA};
  for (int q = 0; q < 4; ++q) {
    newTexture();
    texs::uploadChain(fmt[q], 8, 8, false);
    texs::filters(GL_LINEAR, GL_LINEAR);
    texs::wraps(GL_CLAMP, GL_CLAMP);
    border(0.95f, 0.3f, 0.1f, 0.6f);
    const float x0 = float((q & 1) * 64), y0 = float((q >> 1) * 64);
    texs::quadST(x0, y0, x0 + 64, y0 + 64, -0.37f, 1.29f, -0.21f, 1.33f);
  }
}

// CLAMP_TO_BORDER: NEAREST and LINEAR, RGBA and ALPHA, the border with alpha; and one axis
// clamped to the border while the other repeats.
CONF_CASE(tex_sampling_border_clamp_to_border, "border tex-wrap", 128, 128) {
  setup(128, 128);
  for (int q = 0; q < 4; ++q) {
    newTexture();
    texs::uploadChain(q == 3 ? GL_ALPHA : GL_RGBA, 16, 16, false);
    texs::filters(q == 0 ? GL_NEAREST : GL_LINEAR, q == 0 ? GL_NEAREST : GL_LINEAR);
    texs::wraps(GL_CLAMP_TO_BORDER, q == 2 ? GL_REPEAT : GL_CLAMP_TO_BORDER);
    border(0.1f, 0.7f, 0.95f, 0.35f);
    const float x0 = float((q & 1) * 64), y0 = float((q >> 1) * 64);
    texs::quadST(x0, y0, x0 + 64, y0 + 64, -0.31f, 1.27f, -0.43f, 1.19f);
  }
}

// An image with border = 1 (10x10 given for an 8x8 interior): the reference drops the border
// texels and samples TEXTURE_BORDER_COLOR instead (SPEC_NOTES 0), with GL_CLAMP and LINEAR.
CONF_CASE(tex_sampling_border_image_border, "border", 128, 128) {
  setup(128, 128, GL_REPLACE);
  std::vector<unsigned char> px = texs::pattern(10, 10, 0);
  for (int i = 0; i < 10; ++i)  // a loud border ring that must not show
    for (int c = 0; c < 4; ++c) {
      px[std::size_t(i) * 4 + c] = px[std::size_t(90 + i) * 4 + c] = (unsigned char)(c == 1 ? 255 : 0);
      px[std::size_t(i * 10) * 4 + c] = px[std::size_t(i * 10 + 9) * 4 + c] = (unsigned char)(c == 1 ? 255 : 0);
    }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  texs::filters(GL_LINEAR, GL_LINEAR);
  texs::wraps(GL_CLAMP, GL_CLAMP);
  border(0.8f, 0.2f, 0.6f, 1.0f);
  texs::quadST(0, 0, 128, 128, -0.2f, 1.2f, -0.15f, 1.1f);
}

// GL_CLAMP on a mipmapped texture minified (λ ≈ 1.3 and 2.5+): every level blends the border.
CONF_CASE(tex_sampling_border_clamp_mipmap, "border mipmap", 128, 128) {
  setup(128, 128);
  texs::uploadChain(GL_RGBA, 32, 32);
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  texs::wraps(GL_CLAMP, GL_CLAMP);
  border(0.2f, 0.9f, 0.3f, 0.75f);
  texs::quadST(0, 0, 128, 64, -0.8f, 9.0f, -0.2f, 1.2f);     // 2.45 texels per pixel along s
  texs::quadST(0, 64, 128, 128, -1.6f, 22.9f, -0.3f, 1.1f);  // 6.1 along s
}

// ---- npot ----

// A 5x3 texture magnified with REPEAT and LINEAR: floor(u) mod N at each seam.
CONF_CASE(tex_sampling_npot_repeat, "npot tex-wrap", 128, 128) {
  setup(128, 128);
  texs::uploadChain(GL_RGBA, 5, 3, false);
  texs::filters(GL_LINEAR, GL_LINEAR);
  texs::quadST(0, 0, 64, 128, -1.3f, 2.2f, -0.7f, 1.9f);
  texs::filters(GL_NEAREST, GL_NEAREST);
  texs::quadST(64, 0, 128, 128, -1.13f, 2.41f, -0.62f, 1.87f);
}

// A 13x7 mip chain (13x7, 6x3, 3x1, 1x1) minified with LINEAR_MIPMAP_LINEAR and
// LINEAR_MIPMAP_NEAREST.
CONF_CASE(tex_sampling_npot_mipmap, "npot mipmap", 128, 128) {
  setup(128, 128);
  texs::uploadChain(GL_RGBA, 13, 7);
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  texs::quadST(0, 0, 128, 64, 0.03f, 0.03f + 2.46f * 128 / 13, 0.05f, 0.05f + 64.0f / 7);
  texs::filters(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR);
  texs::quadST(0, 64, 128, 128, 0.03f, 0.03f + 1.3f * 128 / 13, 0.05f, 0.05f + 1.2f * 64 / 7);
}

// A 7x5 texture under every wrap mode (one per band, NEAREST and LINEAR halves).
CONF_CASE(tex_sampling_npot_wraps, "npot tex-wrap", 128, 160) {
  setup(128, 160);
  const GLenum w[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
  for (int b = 0; b < 5; ++b) {
    newTexture();
    texs::uploadChain(GL_RGB, 7, 5, false);
    texs::wraps(w[b], w[b]);
    border(0.5f, 0.1f, 0.9f, 1.0f);
    texs::filters(GL_NEAREST, GL_NEAREST);
    texs::quadST(0, 32.0f * b, 64, 32.0f * b + 32, -1.21f, 2.33f, -0.57f, 1.61f);
    texs::filters(GL_LINEAR, GL_LINEAR);
    texs::quadST(64, 32.0f * b, 128, 32.0f * b + 32, -1.21f, 2.33f, -0.57f, 1.61f);
  }
}

// ---- depth-texture ----

// Shadow comparison, NEAREST, LEQUAL and GREATER: r ramps across the quad, so the pass/fail
// boundary follows the stored depths; DEPTH_TEXTURE_MODE LUMINANCE under MODULATE.
CONF_CASE(tex_sampling_depth_compare_nearest, "depth-texture", 128, 128) {
  setup(128, 128);
  uploadDepth(16, 16);
  texs::filters(GL_NEAREST, GL_NEAREST);
  texs::wraps(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  const float r0[4] = {0.93f, 0.07f, 0.11f, 0.87f};
  texs::quadSTR(0, 0, 128, 64, 0.0f, 1.0f, 0.0f, 1.0f, r0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GREATER);
  const float r1[4] = {0.21f, 0.79f, 0.63f, 0.37f};
  texs::quadSTR(0, 64, 128, 128, 0.0f, 1.0f, 0.0f, 1.0f, r1);
}

// LINEAR with comparison: the reference compares each of the four texels, then filters the 0/1
// results (probed: 2x1 depths 0.25/0.75, r = 0.5 at s = 0.4 gives 76/255). GEQUAL, INTENSITY.
CONF_CASE(tex_sampling_depth_compare_linear, "depth-texture", 128, 128) {
  setup(128, 128, GL_REPLACE);
  uploadDepth(8, 8);
  texs::filters(GL_LINEAR, GL_LINEAR);
  texs::wraps(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
  const float r[4] = {0.15f, 0.85f, 0.55f, 0.45f};
  texs::quadSTR(0, 0, 128, 128, -0.1f, 1.1f, -0.1f, 1.1f, r);
}

// Without comparison the depth is the texel: LUMINANCE, INTENSITY and ALPHA modes, LINEAR, a
// 16-bit format in the last band.
CONF_CASE(tex_sampling_depth_modes, "depth-texture", 128, 128) {
  setup(128, 128, GL_MODULATE);
  const GLenum modes[4] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_LUMINANCE};
  for (int b = 0; b < 4; ++b) {
    newTexture();
    uploadDepth(8, 8, b == 3 ? GL_DEPTH_COMPONENT16 : GL_DEPTH_COMPONENT24);
    texs::filters(GL_LINEAR, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GLint(modes[b]));
    texs::quadST(0, 32.0f * b, 128, 32.0f * b + 32, 0.02f, 0.98f, 0.1f, 0.4f);
  }
}

// A shadow-map style lookup: REPEAT, LINEAR_MIPMAP-less LINEAR minified 2x, LEQUAL, r constant
// 0.5, ALPHA mode under MODULATE (shadowed pixels lose alpha).
CONF_CASE(tex_sampling_depth_minified, "depth-texture", 128, 128) {
  setup(128, 128, GL_MODULATE);
  uploadDepth(64, 64);
  texs::filters(GL_LINEAR, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
  const float r[4] = {0.5f, 0.5f, 0.5f, 0.5f};
  texs::quadSTR(0, 0, 128, 64, 0.01f, 4.01f, 0.02f, 1.02f, r);    // 2 texels per pixel: LINEAR
  texs::quadSTR(0, 64, 128, 128, 0.01f, 0.61f, 0.02f, 0.32f, r);  // magnified: NEAREST
}

// ---- 1D and 3D ----

// 1D textures: LINEAR magnified with REPEAT and MIRRORED_REPEAT, and a mipmapped 1D texture
// minified (λ ≈ 1.3) with LINEAR_MIPMAP_LINEAR.
CONF_CASE(tex_sampling_1d, "tex-filter tex-wrap", 128, 128) {
  conf::pixelOrtho(128, 128);
  glEnable(GL_TEXTURE_1D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int lv = 0, n = 32; n >= 1; ++lv, n /= 2) {
    std::vector<unsigned char> px = texs::pattern(n, 1, lv);
    glTexImage1D(GL_TEXTURE_1D, lv, GL_RGBA, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  texs::quadST(0, 0, 128, 40, -0.7f, 1.9f, 0, 0);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  texs::quadST(0, 40, 128, 80, -0.7f, 1.9f, 0, 0);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  texs::quadST(0, 80, 128, 128, 0.01f, 0.01f + 2.46f * 128 / 32, 0, 0);
}

// 3D textures: an 8x8x8 volume sliced by a quad whose r runs across it, LINEAR with REPEAT and
// CLAMP_TO_EDGE on r, and LINEAR_MIPMAP_LINEAR minified.
CONF_CASE(tex_sampling_3d, "tex-filter tex-wrap", 128, 128) {
  conf::pixelOrtho(128, 128);
  glEnable(GL_TEXTURE_3D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int lv = 0, n = 8; n >= 1; ++lv, n /= 2) {
    std::vector<unsigned char> px(std::size_t(n) * n * n * 4);
    for (int z = 0; z < n; ++z) {
      std::vector<unsigned char> slice = texs::pattern(n, n, lv + z);
      std::copy(slice.begin(), slice.end(), px.begin() + std::size_t(z) * n * n * 4);
    }
    glTexImage3D(GL_TEXTURE_3D, lv, GL_RGBA, n, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  const float r0[4] = {-0.3f, 0.4f, 1.3f, 0.6f};
  texs::quadSTR(0, 0, 64, 64, -0.2f, 1.2f, -0.1f, 1.1f, r0);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  texs::quadSTR(64, 0, 128, 64, -0.2f, 1.2f, -0.1f, 1.1f, r0);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
  const float r1[4] = {0.1f, 0.1f, 0.3f, 0.3f};
  texs::quadSTR(0, 64, 128, 128, 0.02f, 0.02f + 2.46f * 128 / 8, 0.03f, 0.03f + 1.1f * 64 / 8, r1);
}

// Different wraps on s and t, one pair per quadrant, LINEAR magnified.
CONF_CASE(tex_sampling_wrap_mixed, "tex-wrap", 128, 128) {
  setup(128, 128);
  const GLenum pairs[4][2] = {{GL_REPEAT, GL_CLAMP},
                              {GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE},
                              {GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT},
                              {GL_CLAMP_TO_EDGE, GL_REPEAT}};
  for (int q = 0; q < 4; ++q) {
    newTexture();
    texs::uploadChain(GL_RGBA, 8, 8, false);
    texs::filters(GL_LINEAR, GL_LINEAR);
    texs::wraps(pairs[q][0], pairs[q][1]);
    border(0.7f, 0.7f, 0.1f, 0.5f);
    const float x0 = float((q & 1) * 64), y0 = float((q >> 1) * 64);
    texs::quadST(x0, y0, x0 + 64, y0 + 64, -1.17f, 1.91f, -0.83f, 2.07f);
  }
}

// Large coordinates: s and t near ±1000 with REPEAT and MIRRORED_REPEAT still address texels
// by their fraction (s·N·256 stays far below 2^24 here, where the reference is exact too).
CONF_CASE(tex_sampling_wrap_large_coords, "tex-wrap", 128, 128) {
  setup(128, 128);
  texs::uploadChain(GL_RGBA, 16, 16, false);
  texs::filters(GL_LINEAR, GL_LINEAR);
  texs::quadST(0, 0, 128, 64, 1000.13f, 1001.37f, -999.71f, -999.08f);
  texs::wraps(GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT);
  texs::filters(GL_NEAREST, GL_NEAREST);
  texs::quadST(0, 64, 128, 128, -1003.11f, -1001.73f, 1000.21f, 1000.93f);
}

// ---- reduced-precision formats on the filters ----

// RGBA4, RGB5_A1, R3_G3_B2 and LUMINANCE4_ALPHA4 textures filtered bilinearly and trilinearly:
// the reference's 8-bit filter takes them too (their channels fit in unorm8), on the stored,
// bit-replicated values.
CONF_CASE(tex_sampling_reduced_formats, "tex-format tex-filter", 128, 128) {
  setup(128, 128, GL_REPLACE);
  const GLenum fmt[4] = {GL_RGBA4, GL_RGB5_A1, GL_R3_G3_B2, GL_LUMINANCE4_ALPHA4};
  for (int q = 0; q < 4; ++q) {
    newTexture();
    texs::uploadChain(fmt[q], 16, 16);
    texs::filters(q < 2 ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    const float x0 = float((q & 1) * 64), y0 = float((q >> 1) * 64);
    texs::quadST(x0, y0, x0 + 64, y0 + 32, -0.37f, 1.31f, 0.11f, 0.93f);         // magnified
    texs::quadST(x0, y0 + 32, x0 + 64, y0 + 64, 0.03f, 9.87f, 0.05f, 2.51f);     // minified
  }
}

// GL_CLAMP on a 1D texture: LINEAR's border blend at both ends, NEAREST's clamp.
CONF_CASE(tex_sampling_border_1d, "border tex-wrap", 128, 64) {
  conf::pixelOrtho(128, 64);
  glEnable(GL_TEXTURE_1D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  std::vector<unsigned char> px = texs::pattern(8, 1, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  const float c[4] = {0.1f, 0.9f, 0.2f, 0.7f};
  glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, c);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  texs::quadST(0, 0, 128, 32, -0.33f, 1.29f, 0, 0);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  texs::quadST(0, 32, 128, 64, -0.33f, 1.29f, 0, 0);
}

// A non-power-of-two mipmapped ground plane (40x24: 40x24, 20x12, 10x6, 5x3, 2x1, 1x1) with
// CLAMP_TO_EDGE on t and REPEAT on s.
CONF_CASE(tex_sampling_npot_ground, "npot mipmap", 128, 128) {
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  texs::uploadChain(GL_RGB, 40, 24);
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  texs::wraps(GL_REPEAT, GL_CLAMP_TO_EDGE);
  texs::groundPlane(128, 128, 4.0f);
}

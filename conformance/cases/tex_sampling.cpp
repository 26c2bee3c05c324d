// conformance/cases/tex_sampling.cpp — the all-pairs cross of filter x wrap x format x env
// (issue 3; tags tex-filter tex-wrap tex-format tex-env). Factors: the 12 filter pairs (6 min
// filters x NEAREST/LINEAR mag), 5 wraps, 6 base formats, 5 env modes. The table is built in
// code: row (i, j) for filter i in 0..11 and format j in 0..5 takes wrap (i + j) mod 5 and env
// (i + 2j) mod 5. That covers every pair: (filter, wrap) and (filter, env) as j runs over 6
// values (2j mod 5 hits all five), (format, wrap/env) as i runs over 12, and (wrap, env) = (w, e)
// at j = e − w, i = w − j (mod 5), both in range. 72 rows, four per case (one per 64x64
// quadrant), 18 cases.
//
// Each quadrant: a 32x32 texture with an explicit mip chain (each level its own pattern), the
// same wrap on s and t, TEXTURE_BORDER_COLOR set; the bottom half minifies (λ ≈ 1.3 exact, 1.26
// in llvmpipe's arithmetic: away from integers and k + ½), the top half magnifies (λ ≈ −1.3), and
// both halves reach past the texture's edges so the wrap decides pixels.
#include "tex_sampling_util.h"

namespace {

const GLenum kMin[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                        GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
const GLenum kWrap[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
const GLenum kFormat[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
const GLenum kEnv[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};

struct Row {
  GLenum minF, magF, wrap, format, env;
};

Row crossRow(int r) {
  const int i = r / 6, j = r % 6;
  return Row{kMin[i / 2], (i % 2) ? GLenum(GL_LINEAR) : GLenum(GL_NEAREST), kWrap[(i + j) % 5], kFormat[j],
             kEnv[(i + 2 * j) % 5]};
}

void drawRow(const Row& row, float x0, float y0) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  texs::uploadChain(row.format, 32, 32);
  texs::filters(row.minF, row.magF);
  texs::wraps(row.wrap, row.wrap);
  const float border[4] = {0.9f, 0.15f, 0.55f, 0.8f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(row.env));
  const float envColor[4] = {0.2f, 0.5f, 0.9f, 0.6f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
  glColor4f(0.8f, 0.6f, 0.4f, 0.7f);
  // Minified: 64 px across s = −1.96..2.96 (4.92·32/64 = 2.46 texels per pixel), 32 px across
  // t = −0.1..1.1 (1.2 texels per pixel).
  texs::quadST(x0, y0, x0 + 64, y0 + 32, -1.96f, 2.96f, -0.1f, 1.1f);
  // Magnified: 0.406 texels per pixel on both axes, across the left and top edges.
  texs::quadST(x0, y0 + 32, x0 + 64, y0 + 64, -0.15f, 0.662f, 0.75f, 1.156f);
  glDeleteTextures(1, &tex);
}

void drawCross(int caseIndex) {
  conf::pixelOrtho(128, 128);
  glEnable(GL_TEXTURE_2D);
  for (int q = 0; q < 4; ++q) drawRow(crossRow(caseIndex * 4 + q), float((q & 1) * 64), float((q >> 1) * 64));
}

}  // namespace

#define TEX_CROSS_CASE(N)                                                                             \
  CONF_CASE(tex_sampling_cross_##N, "tex-filter tex-wrap tex-format tex-env", 128, 128) { drawCross(N); }

TEX_CROSS_CASE(0)
TEX_CROSS_CASE(1)
TEX_CROSS_CASE(2)
TEX_CROSS_CASE(3)
TEX_CROSS_CASE(4)
TEX_CROSS_CASE(5)
TEX_CROSS_CASE(6)
TEX_CROSS_CASE(7)
TEX_CROSS_CASE(8)
TEX_CROSS_CASE(9)
TEX_CROSS_CASE(10)
TEX_CROSS_CASE(11)
TEX_CROSS_CASE(12)
TEX_CROSS_CASE(13)
TEX_CROSS_CASE(14)
TEX_CROSS_CASE(15)
TEX_CROSS_CASE(16)
TEX_CROSS_CASE(17)

// conformance/cases/stress_extremes.cpp — the issue-5 stress scenes that have a defined image,
// against the reference: inside the viewport, huge and near-eye geometry must meet the
// foundation's bar, and far texture coordinates, LOD extremes and a grazing plane the texturing
// bar. tests/stress/ checks the same extremes against double-precision expectations; these
// cases check that our error there is no greater than the reference's (same pixels).
#include <cmath>
#include <vector>

#include "Case.h"

namespace {

void windowOrtho(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// SplitMix64 (as tests/unit/GLTestUtil.h): the same triangles on both sides.
struct Rng {
  unsigned long long s;
  unsigned long long next() {
    unsigned long long z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double a, double b) { return a + (b - a) * double(next() >> 11) * (1.0 / 9007199254740992.0); }
};

// Smooth quads and a triangle whose corners lie 10^6 and 10^8 pixels out, split through the
// viewport: every pixel drawn once, colours from the plane equation.
void hugeGeometry(double L) {
  windowOrtho(64, 64);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0.2f), glVertex2d(-L, -L * 0.5);
  glColor3f(0, 1, 0.4f), glVertex2d(L * 0.75, -L);
  glColor3f(0, 0, 0.9f), glVertex2d(0.3 * L, L);
  glEnd();
}

}  // namespace

CONF_CASE(stress_huge_triangle_1e6, "stress clip", 64, 64) { hugeGeometry(1e6); }
CONF_CASE(stress_huge_triangle_1e8, "stress clip", 64, 64) { hugeGeometry(1e8); }

// Twenty triangles with vertices within 10^-7 of the eye plane, behind the eye and in front,
// up to 10^3 eye units sideways, under glFrustum(-1,1,-1,1,1,100), each its own flat colour.
CONF_CASE(stress_near_eye_triangles, "stress clip", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 100);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  Rng rng{41};
  glBegin(GL_TRIANGLES);
  for (int t = 0; t < 20; ++t) {
    glColor3ub(GLubyte(40 + 10 * t), GLubyte(250 - 9 * t), GLubyte(17 * t));
    for (int k = 0; k < 3; ++k) {
      const int kind = int(rng.next() % 4);
      const double ez = kind == 0 ? -rng.uniform(-1e-7, 1e-7) : kind == 1 ? rng.uniform(0.1, 5.0) : -rng.uniform(1.5, 50.0);
      const double spread = kind == 2 ? 1e3 : 3.0;
      glVertex3d(rng.uniform(-spread, spread), rng.uniform(-spread, spread), ez);
    }
  }
  glEnd();
}

// Far texture coordinates: 256 texels in one row (texel i = (i, 255 - i, 77)), one texel per
// pixel, each 4-pixel band starting at s0 = 0, 10^2 ... 10^6 and negative, REPEAT or
// MIRRORED_REPEAT, NEAREST: where float coordinates lose texels, the same texels.
static void farTexcoords(GLenum wrap) {
  windowOrtho(256, 64);
  std::vector<GLubyte> texels(256 * 4);
  for (int i = 0; i < 256; ++i) {
    texels[size_t(i) * 4] = GLubyte(i);
    texels[size_t(i) * 4 + 1] = GLubyte(255 - i);
    texels[size_t(i) * 4 + 2] = 77;
    texels[size_t(i) * 4 + 3] = 255;
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrap));
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  const double starts[] = {0, 1e2, 1e3, 1e4, 3e4, 1e5, 3e5, 1e6, -1e2, -1e4, -1e5, -1e6, 12345.678, -98765.4321, 7e5, 5e5};
  glBegin(GL_QUADS);
  for (int b = 0; b < 16; ++b) {
    const float s0 = float(starts[b] + 0.001), s1 = float(starts[b] + 1.001);
    glTexCoord2f(s0, 0.5f), glVertex2i(0, 4 * b);
    glTexCoord2f(s1, 0.5f), glVertex2i(256, 4 * b);
    glTexCoord2f(s1, 0.5f), glVertex2i(256, 4 * b + 4);
    glTexCoord2f(s0, 0.5f), glVertex2i(0, 4 * b + 4);
  }
  glEnd();
}

CONF_CASE(stress_far_texcoords_repeat, "stress tex-wrap", 256, 64) { farTexcoords(GL_REPEAT); }
CONF_CASE(stress_far_texcoords_mirrored, "stress tex-wrap", 256, 64) { farTexcoords(GL_MIRRORED_REPEAT); }

// LOD extremes: a 64² texture with 7 solid levels, NEAREST_MIPMAP_NEAREST; bands with zero
// derivatives, 10^6 texels per pixel, and LOD biases of ±1e30 and 2.2 (clamped to the maximum).
CONF_CASE(stress_lod_extremes, "stress lod", 64, 64) {
  windowOrtho(64, 64);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  for (int l = 0, n = 64; l < 7; ++l, n /= 2) {
    std::vector<GLubyte> px(size_t(n) * size_t(n) * 4);
    for (size_t i = 0; i < px.size(); i += 4) {
      px[i] = GLubyte(10 + 35 * l), px[i + 1] = GLubyte(250 - 30 * l), px[i + 2] = GLubyte(17 * l + 3), px[i + 3] = 255;
    }
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  struct Band {
    float s1, bias;
  };
  // Each band 8 rows; s spans s1 across 64 pixels (64 texels: s1 = 1 is one texel per pixel).
  const Band bands[] = {{0, 0}, {1e6f, 0}, {1, 2.2f}, {1, 1e30f}, {1e6f, -1e30f}, {1, -1e30f}, {4, 0.7f}, {1e3f, -3}};
  for (int b = 0; b < 8; ++b) {
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, bands[b].bias);
    // t spans 1/8 over the 8 rows (8 texels): the same ρ as s at one texel per pixel.
    const float t0 = b / 8.0f, t1 = t0 + (bands[b].s1 == 0 ? 0 : 0.125f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.3f, t0), glVertex2i(0, 8 * b);
    glTexCoord2f(0.3f + bands[b].s1, t0), glVertex2i(64, 8 * b);
    glTexCoord2f(0.3f + bands[b].s1, t1), glVertex2i(64, 8 * b + 8);
    glTexCoord2f(0.3f, t1), glVertex2i(0, 8 * b + 8);
    glEnd();
  }
}

// A ground plane over a 4,000:1 depth range (glFrustum(-0.5,0.5,-0.5,0.5,0.5,5000), the plane
// y = -1 from z = -0.5 to -2000, 3000 wide), smooth colours along it and a 4096 x 1 NEAREST
// texture across it: perspective-correct interpolation where the rays graze the plane. (The
// 10^7:1 version of tests/stress/GrazingPlaneStressTest.cpp fails on main: a wedge of pixels at
// the near edge is missing, where the reference draws them; it is a DISABLED test there.)
CONF_CASE(stress_grazing_plane, "stress projective", 128, 128) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, 5000);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_SMOOTH);
  std::vector<GLubyte> texels(4096 * 4);
  for (int i = 0; i < 4096; ++i) {
    texels[size_t(i) * 4] = GLubyte(i & 255), texels[size_t(i) * 4 + 1] = GLubyte(i >> 8);
    texels[size_t(i) * 4 + 2] = 255, texels[size_t(i) * 4 + 3] = 255;
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4096, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1), glTexCoord2f(0, 0.5f), glVertex3f(-3000, -1, -0.5f);
  glColor3f(1, 1, 1), glTexCoord2f(0, 0.5f), glVertex3f(3000, -1, -0.5f);
  glColor3f(0.2f, 0.5f, 1), glTexCoord2f(1, 0.5f), glVertex3f(3000, -1, -2000);
  glColor3f(0.2f, 0.5f, 1), glTexCoord2f(1, 0.5f), glVertex3f(-3000, -1, -2000);
  glEnd();
}

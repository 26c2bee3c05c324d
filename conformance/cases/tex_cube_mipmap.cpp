// conformance/cases/tex_cube_mipmap.cpp — mipmapped cube maps (tags cube-map mipmap): levels
// given per face with glTexImage2D on the face targets or built by gluBuild2DMipmaps on each
// face target; the level chosen by λ from the derivatives of the face coordinates (GL 1.5
// §3.8.6: the selected face is sampled as a 2D texture of the cube's level size), with
// LINEAR_MIPMAP_LINEAR, NEAREST_MIPMAP_NEAREST and NEAREST_MIPMAP_LINEAR; levels made by
// GENERATE_MIPMAP per face; λ of a reflection-mapped mirror in perspective, where the
// derivatives of the direction differ from pixel to pixel within a 2x2 quad.
//
// In the level tiles every face's levels are solid and distinct (CubeUtil.h levelColor: red and
// green name the level, blue the face), so the chosen level and the trilinear weight show as
// colours. λ comes from the geometry (a tile whose face coordinates are affine in the window,
// SPEC_NOTES 3.1) plus TEXTURE_LOD_BIAS for the higher levels, kept away from integers and
// from k + ½ (llvmpipe's λ is approximate and its NEAREST_MIPMAP ties differ, SPEC_NOTES 0).
#include <vector>

#include "CubeUtil.h"

namespace {

constexpr int kFace = 128;  // levels 0..7

// A 32-pixel tile on face `face` at (x0, y0) whose face coordinates span `texelsPerPixel` texels
// of level 0 per pixel in x and y: λ = log2(texelsPerPixel).
void lodTile(int face, float x0, float y0, float texelsPerPixel) {
  float c[3], a[3], b[3];
  cube::faceAxes(face, c, a, b);
  const float span = texelsPerPixel * 32 * 2 / kFace;  // in face units (the face is 2 wide)
  cube::directionTile(x0, y0, x0 + 32, y0 + 32, c, a, b, -0.5f * span + 0.11f, 0.5f * span + 0.11f, -0.5f * span - 0.07f,
                0.5f * span - 0.07f);
}

// Six columns (faces 0..5), four rows: λ ≈ 0.4, 1.3 (geometry), 1.3 + bias 1.3, 0.4 + bias 3.3.
void levelTiles() {
  const float tpp[4] = {1.3195f, 2.4623f, 2.4623f, 1.3195f}, bias[4] = {0, 0, 1.3f, 3.3f};
  for (int row = 0; row < 4; ++row) {
    glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_LOD_BIAS, bias[row]);
    for (int f = 0; f < 6; ++f) lodTile(f, float(f) * 32, float(row) * 32, tpp[row]);
  }
}

void setup(int w, int h) {
  conf::pixelOrtho(w, h);
  cube::replaceEnv();
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t);
  cube::wraps(GL_CLAMP_TO_EDGE);
}

// A 160x160 face image for gluBuild2DMipmaps (resized to 128x128 by GLU): gradients, a
// 16-texel checker and the face's blue.
std::vector<unsigned char> skyImage(int face) {
  const int n = 160;
  std::vector<unsigned char> px(std::size_t(n) * n * 4);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      unsigned char* p = &px[(std::size_t(y) * n + x) * 4];
      const bool on = ((x / 16) + (y / 16)) & 1;
      p[0] = (unsigned char)(on ? 40 + x : 230 - x);
      p[1] = (unsigned char)(20 + y + (on ? 50 : 0));
      p[2] = (unsigned char)(20 + face * 45);
      p[3] = (unsigned char)(on ? 255 : 180);
    }
  return px;
}

}  // namespace

CONF_CASE(tex_cube_mipmap_levels_trilinear, "cube-map mipmap", 192, 128) {
  setup(192, 128);
  cube::solidChain(kFace);
  cube::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  levelTiles();
}

CONF_CASE(tex_cube_mipmap_levels_nearest, "cube-map mipmap", 192, 128) {
  setup(192, 128);
  cube::solidChain(kFace);
  cube::filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
  levelTiles();
}

// A sky box seen through a wide camera (half-angle 65°) rotated to see five faces, solid levels
// with NEAREST_MIPMAP_LINEAR and LOD bias 1.2: λ grows towards the corners of the view and across each face, so
// the level bands and the face seams show together.
CONF_CASE(tex_cube_mipmap_skybox_levels, "cube-map mipmap", 128, 128) {
  setup(128, 128);
  cube::solidChain(kFace);
  cube::filters(GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST);
  glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_LOD_BIAS, 1.2f);  // more bands in view
  float r[9];
  cube::rotation(37, 0.6f, 1, 0.3f, r);
  cube::skyQuad(128, 128, r, 2.15f, 2.15f);
}

// The classic sky box: gluBuild2DMipmaps on each face target (160x160 resized to 128x128, SGI's
// box filter, byte-identical on both sides), LINEAR_MIPMAP_LINEAR, seen through the same camera
// rotated another way.
CONF_CASE(tex_cube_mipmap_skybox_glu, "cube-map mipmap", 128, 128) {
  setup(128, 128);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < 6; ++f) {
    const std::vector<unsigned char> px = skyImage(f);
    gluBuild2DMipmaps(cube::faceTarget(f), GL_RGBA, 160, 160, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  cube::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  float r[9];
  cube::rotation(-52, 1, 0.35f, -0.5f, r);
  cube::skyQuad(128, 128, r, 2.15f, 2.15f);
}

// GENERATE_MIPMAP on the cube object: each face upload (and a glTexSubImage2D on +Y afterwards)
// makes that face's chain from its level 0 (SPEC_NOTES 0: llvmpipe's box rounding), sampled at
// the level tiles' λ with LINEAR_MIPMAP_LINEAR. Faces are the 32x32 patterned images.
CONF_CASE(tex_cube_mipmap_generate, "cube-map mipmap", 192, 128) {
  setup(192, 128);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int n = 32;
  for (int f = 0; f < 6; ++f) {
    const std::vector<unsigned char> px = cube::faceImage(f, n, unsigned(f + 1));
    glTexImage2D(cube::faceTarget(f), 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  std::vector<unsigned char> sub(8 * 8 * 4);
  for (std::size_t i = 0; i < sub.size(); ++i) sub[i] = (unsigned char)((i % 4 == 3) ? 255 : 40 + (i * 37) % 200);
  glTexSubImage2D(cube::faceTarget(2), 0, 12, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  cube::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  // λ ≈ 0.4, 1.3, 2.3 and 3.4 of the 32x32 base: 32-pixel tiles spanning 1.3, 2.5 (the whole face
  // and beyond into the neighbours) and, with bias, more.
  const float span[4] = {1.32f, 2.46f, 2.46f, 2.46f}, bias[4] = {0, 0, 1.0f, 2.1f};
  for (int row = 0; row < 4; ++row) {
    glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_LOD_BIAS, bias[row]);
    for (int f = 0; f < 6; ++f) {
      float c[3], a[3], b[3];
      cube::faceAxes(f, c, a, b);
      const float h = 0.5f * span[row] * 32 * 2 / n / 2;  // half-span in face units (32 px tile)
      cube::directionTile(float(f) * 32, float(row) * 32, float(f) * 32 + 32, float(row) * 32 + 32, c, a, b,
                          -h + 0.013f, h + 0.013f, -h - 0.021f, h - 0.021f);
    }
  }
}

// A reflection-mapped mirror floor in perspective over the solid levels (LINEAR_MIPMAP_LINEAR):
// the reflected direction is interpolated perspective-correctly, so its differences across a
// 2x2 quad differ between the quad's rows and columns, and λ (the colour) shows which
// differences each pixel's quotient-rule derivative takes (lp_build_ddx / ddy are per row and
// per column, not one per quad). The second case has an odd height, so llvmpipe's quads (aligned
// from the top of its y-down buffer) pair other GL rows.
void mirrorFloor() {
  cube::camera();
  cube::replaceEnv();
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t);
  cube::solidChain(kFace);
  cube::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  cube::wraps(GL_CLAMP_TO_EDGE);
  cube::genSTR(GL_REFLECTION_MAP);
  glTranslatef(0.13f, -0.8f, 0);
  glRotatef(8, 0, 1, 0);
  glNormal3f(0.05f, 1, 0.1f);
  glBegin(GL_QUADS);
  glVertex3f(-3, 0, -1.2f);
  glVertex3f(3, 0, -1.2f);
  glVertex3f(3, 0, -20);
  glVertex3f(-3, 0, -20);
  glEnd();
}

CONF_CASE(tex_cube_mipmap_mirror_floor, "cube-map mipmap texgen-reflection", 96, 96) { mirrorFloor(); }

CONF_CASE(tex_cube_mipmap_mirror_floor_odd, "cube-map mipmap texgen-reflection", 96, 95) { mirrorFloor(); }

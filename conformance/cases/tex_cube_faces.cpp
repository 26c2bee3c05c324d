// conformance/cases/tex_cube_faces.cpp — cube-map face selection and the per-face (s, t) of GL 1.5
// §3.8.6 Table 3.19, sampled from explicit glTexCoord3f directions (tag cube-map): all six faces
// in a grid of tiles that run past each face's edges into its four neighbours, NEAREST and
// LINEAR (filtering stays within the selected face: the reference does not filter seamlessly,
// GL_TEXTURE_CUBE_MAP_SEAMLESS being off), directions of other magnitudes, tiles centred on the
// cube's corners where three faces meet, and exact and near ties (|x| = |y| etc.), where the
// reference's choice of face is what we must match.
//
// Each face's texels carry their x in red, their y in green and the face in blue (CubeUtil.h
// faceTexel), so a wrong face, a flipped axis or an off-by-one texel changes the colour.
#include "CubeUtil.h"

namespace {

void setup(int w, int h) {
  conf::pixelOrtho(w, h);
  cube::replaceEnv();
}

}  // namespace

// The six faces, 8x8 texels each, NEAREST, in 64-pixel tiles spanning 1.3 face half-widths: the
// centre 49 pixels of each tile are its face, the borders show the neighbours (seen from inside
// the cube, so their orientation is the table's).
CONF_CASE(tex_cube_faces_nearest, "cube-map tex-filter", 192, 128) {
  setup(192, 128);
  cube::patternedCube(8, GL_NEAREST);
  cube::faceGrid(64, 1.3f);
}

// The same with LINEAR: inside a face the bilinear weights show; at the face boundaries each
// side clamps to its own edge texels (CLAMP_TO_EDGE), so the colour jumps across the seam.
CONF_CASE(tex_cube_faces_linear, "cube-map tex-filter", 192, 128) {
  setup(192, 128);
  cube::patternedCube(8, GL_LINEAR);
  cube::faceGrid(64, 1.3f);
}

// Directions scaled by k (0.04 .. 300, and negative, which looks at the opposite face): the face
// coordinates are sc/|ma|, so only the sign matters. 16x16 hashed faces, LINEAR.
CONF_CASE(tex_cube_faces_magnitudes, "cube-map tex-filter", 192, 128) {
  setup(192, 128);
  cube::patternedCube(16, GL_LINEAR, 7);
  const float k[6] = {0.04f, 3.7f, 300.0f, -1.0f, -0.25f, 17.0f};
  for (int f = 0; f < 6; ++f) cube::faceTile(f, float(f % 3) * 64, float(f / 3) * 64, 64, 1.2f, k[f]);
}

// Corners of a quad with different magnitudes (0.4, 2.5, 1, 5.3 times the face grid's): the
// interpolated direction is no longer a uniform scale of a tile's, so the face coordinates are
// projective in the window and the per-fragment divide by |ma| shows. NEAREST, 8x8 faces.
CONF_CASE(tex_cube_faces_projective, "cube-map tex-filter", 192, 128) {
  setup(192, 128);
  cube::patternedCube(8, GL_NEAREST);
  const float km[4] = {0.4f, 2.5f, 1.0f, 5.3f};
  for (int f = 0; f < 6; ++f) {
    float c[3], a[3], b[3];
    cube::faceAxes(f, c, a, b);
    const float x0 = float(f % 3) * 64, y0 = float(f / 3) * 64;
    const float xs[4] = {x0, x0 + 64, x0 + 64, x0}, ys[4] = {y0, y0, y0 + 64, y0 + 64};
    const float us[4] = {-1.27f, 1.31f, 1.31f, -1.27f}, vs[4] = {-1.22f, -1.22f, 1.36f, 1.36f};
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; ++i) {
      float d[3];
      for (int j = 0; j < 3; ++j) d[j] = km[(i + f) % 4] * (c[j] + us[i] * a[j] + vs[i] * b[j]);
      glTexCoord3fv(d);
      glVertex2f(xs[i], ys[i]);
    }
    glEnd();
  }
}

// Tiles centred on the eight corners (±1, ±1, ±1): three faces meet in each, along three edges
// that run through the tile at angles. 8x8 faces, LINEAR (left 4 tiles) and NEAREST (right 4).
CONF_CASE(tex_cube_corners, "cube-map tex-filter", 192, 96) {
  setup(192, 96);
  const GLuint t = cube::patternedCube(8, GL_LINEAR);
  for (int k = 0; k < 8; ++k) {
    if (k == 4) {
      glBindTexture(GL_TEXTURE_CUBE_MAP, t);
      cube::filters(GL_NEAREST, GL_NEAREST);
    }
    const float sg[3] = {(k & 1) ? -1.0f : 1.0f, (k & 2) ? -1.0f : 1.0f, (k & 4) ? -1.0f : 1.0f};
    // In sign-folded coordinates: c = (1, 1, 1), a ⟂ c, b ⟂ c and a.
    const float c0[3] = {1, 1, 1}, a0[3] = {0.9f, -0.9f, 0}, b0[3] = {0.5f, 0.5f, -1.0f};
    float c[3], a[3], b[3];
    for (int j = 0; j < 3; ++j) c[j] = sg[j] * c0[j], a[j] = sg[j] * a0[j], b[j] = sg[j] * b0[j];
    const float x0 = float(k % 4) * 48, y0 = float(k / 4) * 48, px = 2.0f / 48;
    cube::directionTile(x0, y0, x0 + 48, y0 + 48, c, a, b, -1 + 0.3f * px, 1 + 0.3f * px, -1 + 0.15f * px,
                        1 + 0.15f * px);
  }
}

// Exact ties, one direction per 8x8 block, the texture coordinate constant over the block (so
// every pixel sees exactly the direction given). Columns: the 26 directions with components in
// {−1, 0, 1} (6 axes, 12 two-way ties, 8 three-way ties). Rows, bottom up: NEAREST at magnitude
// 1; NEAREST at 2.5; NEAREST with the first tied component made larger by 2^-10 (that axis must
// win); NEAREST with the last one larger; LINEAR at magnitude 1; LINEAR at 0.3. On the selected
// face the tie directions land on its edges and corners (s, t ∈ {0, ½, 1}).
CONF_CASE(tex_cube_ties, "cube-map tex-filter", 208, 48) {
  setup(208, 48);
  const GLuint t = cube::patternedCube(8, GL_NEAREST);
  for (int row = 0; row < 6; ++row) {
    if (row == 4) {
      glBindTexture(GL_TEXTURE_CUBE_MAP, t);
      cube::filters(GL_LINEAR, GL_LINEAR);
    }
    const float mag = row == 1 ? 2.5f : row == 5 ? 0.3f : 1.0f;
    int col = 0;
    for (int code = 0; code < 27; ++code) {
      float d[3] = {float(code % 3) - 1, float((code / 3) % 3) - 1, float(code / 9) - 1};
      if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
      if (row == 2 || row == 3) {
        // Nudge the first (row 2) or last (row 3) non-zero component away from the tie.
        const int order[3] = {0, 1, 2};
        for (int i = 0; i < 3; ++i) {
          const int j = row == 2 ? order[i] : order[2 - i];
          if (d[j] != 0) {
            d[j] *= 1.0f + 1.0f / 1024;
            break;
          }
        }
      }
      for (float& v : d) v *= mag;
      const float x0 = float(col) * 8, y0 = float(row) * 8;
      glBegin(GL_QUADS);
      glTexCoord3fv(d);
      glVertex2f(x0, y0);
      glVertex2f(x0 + 8, y0);
      glVertex2f(x0 + 8, y0 + 8);
      glVertex2f(x0, y0 + 8);
      glEnd();
      ++col;
    }
  }
}

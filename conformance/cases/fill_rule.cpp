// conformance/cases/fill_rule.cpp — coverage and the tie rule on shared edges.
//
// Most cases here draw flat-shaded triangles whose neighbours get very different colours, so any
// pixel covered by the wrong triangle (or by none, or by both) shows as a full-scale difference.
// Cases named *_grid put every vertex on the 1/256-pixel lattice (integer and .5 coordinates under
// glOrtho(0, w, 0, h)), where coverage must match the reference exactly; the others use arbitrary
// coordinates.
#include "CaseUtil.h"

#include <cmath>

namespace {

using conf::pixelOrtho;

constexpr double kPi = 3.14159265358979323846;


// A colour that differs strongly between consecutive indices.
void hashColor(unsigned i) {
  unsigned h = (i + 1) * 2654435761u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  glColor3ub(static_cast<GLubyte>(h >> 24), static_cast<GLubyte>(h >> 16),
             static_cast<GLubyte>(h >> 8));
}

// Deterministic pseudo-random numbers in [0, 1).
struct Lcg {
  unsigned s;
  double next() {
    s = s * 1664525u + 1013904223u;
    return (s >> 8) / 16777216.0;
  }
};

}  // namespace

// A 32x32 grid of 2x2-pixel cells, each split into two triangles (alternating diagonals) with
// integer vertices: every diagonal passes through pixel centres, so each centre must go to
// exactly one triangle, the one the reference picks.
CONF_CASE(fill_grid_32x32_tris, "fill-rule", 64, 64) {
  pixelOrtho(64, 64);
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  unsigned n = 0;
  for (int cy = 0; cy < 32; ++cy) {
    for (int cx = 0; cx < 32; ++cx) {
      const float x0 = cx * 2.0f, y0 = cy * 2.0f, x1 = x0 + 2, y1 = y0 + 2;
      if ((cx + cy) & 1) {
        hashColor(n++);
        glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
        hashColor(n++);
        glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
      } else {
        hashColor(n++);
        glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x0, y1);
        hashColor(n++);
        glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
      }
    }
  }
  glEnd();
}

// Tiny triangles on a 1.5-pixel lattice starting at a pixel centre, so vertices alternate between
// pixel centres and pixel corners and edges of every slope hit centres; odd 37x29 buffer.
CONF_CASE(fill_tiny_halfpix_grid, "fill-rule", 37, 29) {
  pixelOrtho(37, 29);
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  unsigned n = 0;
  for (int j = 0; j < 19; ++j) {
    for (int i = 0; i < 24; ++i) {
      const float x0 = 0.5f + 1.5f * i, y0 = 0.5f + 1.5f * j, x1 = x0 + 1.5f, y1 = y0 + 1.5f;
      if ((i * 7 + j * 3) % 3 == 0) {
        hashColor(n++);
        glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
        hashColor(n++);
        glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
      } else {
        hashColor(n++);
        glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x0, y1);
        hashColor(n++);
        glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
      }
    }
  }
  glEnd();
}

// A flat fan whose centre is a pixel centre and whose rim vertices step one pixel at a time around
// a square: many spokes run exactly through pixel centres at many slopes (exact lattice).
CONF_CASE(fill_fan_spokes_grid, "fill-rule", 64, 64) {
  pixelOrtho(64, 64);
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(32.5f, 32.5f);
  unsigned n = 0;
  auto rim = [&](float x, float y) {
    hashColor(n++);
    glVertex2f(x, y);
  };
  const float lo = 4, hi = 60;
  for (int x = 4; x < 60; ++x) rim(x, lo);
  for (int y = 4; y < 60; ++y) rim(hi, y);
  for (int x = 60; x > 4; --x) rim(x, hi);
  for (int y = 60; y >= 4; --y) rim(lo, y);
  glEnd();
}

// Two fans of 96 thin triangles with arbitrary (cos/sin) rim vertices: a flat one around a pixel
// centre and a smooth one around a pixel corner; no gaps or doubles along the spokes.
CONF_CASE(fill_fan_thin_arbitrary, "fill-rule", 128, 96) {
  pixelOrtho(128, 96);
  const int k = 96;
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex2d(32.5, 48.5);
  for (int i = 0; i <= k; ++i) {
    const double a = 2 * kPi * i / k;
    hashColor(static_cast<unsigned>(i % k));
    glVertex2d(32.5 + 30.3 * std::cos(a), 48.5 + 41.7 * std::sin(a));
  }
  glEnd();
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex2d(96.0, 48.0);
  for (int i = 0; i <= k; ++i) {
    const double a = 2 * kPi * i / k + 0.1;
    glColor3d(0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a), (i % 2) ? 1.0 : 0.0);
    glVertex2d(96.0 + 29.0 * std::cos(a), 48.0 + 44.0 * std::sin(a));
  }
  glEnd();
}

// Stacked flat triangle strips whose vertices sit on pixel centres and corners; the horizontal
// edges shared between strips run along a row of pixel centres (top/bottom tie rule).
CONF_CASE(fill_strip_zigzag_grid, "fill-rule", 64, 64) {
  pixelOrtho(64, 64);
  glShadeModel(GL_FLAT);
  unsigned n = 0;
  const float rows[] = {2.5f, 9.5f, 14.0f, 20.5f, 27.5f, 33.0f, 40.5f, 47.5f, 52.0f, 61.5f};
  for (int r = 0; r + 1 < 10; ++r) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 22; ++i) {
      const float x = 1.5f + i * 2.75f + ((r & 1) ? 0.5f : 0.0f);
      hashColor(n++);
      glVertex2f(x, (i & 1) ? rows[r + 1] : rows[r]);
    }
    glEnd();
  }
}

// Slivers thinner than a pixel (vertical, horizontal, diagonal) at 1/16-pixel offsets: each covers
// a column/row of centres or nothing, and zero-width ones draw nothing.
CONF_CASE(fill_slivers_grid, "fill-rule", 64, 64) {
  pixelOrtho(64, 64);
  glShadeModel(GL_FLAT);
  unsigned n = 0;
  glBegin(GL_TRIANGLES);
  // Vertical slivers 0.25 px wide, base sliding across a pixel in 1/16 steps.
  for (int i = 0; i < 16; ++i) {
    const float x = 2.0f + i * 1.5f + i / 16.0f;
    hashColor(n++);
    glVertex2f(x, 2.0f); glVertex2f(x + 0.25f, 2.0f); glVertex2f(x + 0.125f, 30.0f);
  }
  // Horizontal slivers 0.375 px tall.
  for (int i = 0; i < 16; ++i) {
    const float y = 33.0f + i * 1.5f + i / 16.0f;
    hashColor(n++);
    glVertex2f(2.0f, y); glVertex2f(30.0f, y + 0.1875f); glVertex2f(2.0f, y + 0.375f);
  }
  // Thin diagonal slivers.
  for (int i = 0; i < 12; ++i) {
    const float x = 34.0f + i * 2.3125f;
    hashColor(n++);
    glVertex2f(x, 2.0f); glVertex2f(x + 0.5f, 2.0f); glVertex2f(x + 6.0f, 30.0f);
  }
  // Zero-width (degenerate) slivers: nothing.
  for (int i = 0; i < 6; ++i) {
    const float x = 36.5f + i * 4.0f;
    hashColor(n++);
    glVertex2f(x, 34.0f); glVertex2f(x, 34.0f); glVertex2f(x, 60.0f);
    glVertex2f(x - 1.5f, 36.0f); glVertex2f(x + 0.5f, 40.0f); glVertex2f(x + 2.5f, 44.0f);
  }
  glEnd();
}

// Sub-pixel triangles (area below one pixel) at 1/8-pixel offsets: each lights one centre or
// none, depending on exactly where its edges fall.
CONF_CASE(fill_subpixel_tris_grid, "fill-rule", 37, 29) {
  pixelOrtho(37, 29);
  glShadeModel(GL_FLAT);
  unsigned n = 0;
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < 9; ++j) {
    for (int i = 0; i < 12; ++i) {
      const float x = 1.0f + 3 * i + ((i + j) % 8) / 8.0f;
      const float y = 1.0f + 3 * j + ((i * 3 + j) % 8) / 8.0f;
      hashColor(n++);
      static const float kShapes[4][6] = {{0, 0, 0.75f, 0, 0, 0.75f},
                                          {0.875f, 0, 0.875f, 0.875f, 0, 0.5f},
                                          {0, 0, 1.0f, 0.5f, 0.25f, 1.0f},
                                          {0.5f, 0, 0.5f, 1.0f, 0, 0.5f}};
      const float* t = kShapes[(i + 2 * j) % 4];
      for (int k = 0; k < 3; ++k) glVertex2f(x + t[2 * k], y + t[2 * k + 1]);
    }
  }
  glEnd();
}

// Squares with corners on pixel centres, on pixel corners and at quarter positions, each split
// into two triangles (both diagonals): the classic left/bottom-edge-in tie rule.
CONF_CASE(fill_squares_grid, "fill-rule", 64, 48) {
  pixelOrtho(64, 48);
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  auto square = [](float x0, float y0, float x1, float y1, bool diag, unsigned c) {
    hashColor(c);
    if (diag) {
      glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
      hashColor(c + 100);
      glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    } else {
      glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x0, y1);
      hashColor(c + 100);
      glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    }
  };
  square(10.5f, 10.5f, 20.5f, 20.5f, true, 1);   // centres
  square(20.5f, 10.5f, 30.5f, 20.5f, false, 2);  // shares the x = 20.5 edge with the first
  square(10.5f, 20.5f, 20.5f, 30.5f, false, 3);  // shares the y = 20.5 edge
  square(34.0f, 4.0f, 44.0f, 14.0f, true, 4);    // corners
  square(46.25f, 4.25f, 56.75f, 14.75f, false, 5);
  square(34.5f, 20.0f, 38.5f, 24.0f, true, 6);
  square(40.0f, 20.5f, 44.0f, 24.5f, false, 7);
  for (int i = 0; i < 8; ++i)  // unit squares centred on pixel corners / centres
    square(2.0f + i * 7.5f, 36.0f + (i & 1) * 0.5f, 3.0f + i * 7.5f, 37.0f + (i & 1) * 0.5f,
           (i & 2) != 0, 10 + i);
  glEnd();
}

// A jittered 16x12 mesh of shared-vertex triangles with arbitrary float vertices: every pixel
// covered exactly once, by the same triangle as on the reference.
CONF_CASE(fill_mesh_jitter_arbitrary, "fill-rule", 128, 96) {
  pixelOrtho(128, 96);
  glShadeModel(GL_FLAT);
  float vx[13][17], vy[13][17];
  Lcg rng{12345};
  for (int j = 0; j <= 12; ++j) {
    for (int i = 0; i <= 16; ++i) {
      const bool edgeX = i == 0 || i == 16, edgeY = j == 0 || j == 12;
      vx[j][i] = 4.0f + i * 7.5f + (edgeX ? 0.0f : static_cast<float>(rng.next() * 5.0 - 2.5));
      vy[j][i] = 3.0f + j * 7.5f + (edgeY ? 0.0f : static_cast<float>(rng.next() * 5.0 - 2.5));
    }
  }
  unsigned n = 0;
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < 12; ++j) {
    for (int i = 0; i < 16; ++i) {
      hashColor(n++);
      glVertex2f(vx[j][i], vy[j][i]); glVertex2f(vx[j][i + 1], vy[j][i + 1]);
      glVertex2f(vx[j + 1][i + 1], vy[j + 1][i + 1]);
      hashColor(n++);
      glVertex2f(vx[j][i], vy[j][i]); glVertex2f(vx[j + 1][i + 1], vy[j + 1][i + 1]);
      glVertex2f(vx[j + 1][i], vy[j + 1][i]);
    }
  }
  glEnd();
}

// Edges that miss pixel centres by exactly +-1/256 pixel (one step of the reference's snapping
// lattice): a centre 1/256 inside is covered, 1/256 outside is not.
CONF_CASE(fill_edge_1_256_grid, "fill-rule", 64, 64) {
  pixelOrtho(64, 64);
  glShadeModel(GL_FLAT);
  const float e = 1.0f / 256.0f;
  unsigned n = 0;
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 6; ++i) {
    const float d = (i - 3 + (i >= 3)) * e;  // -3e..-1e, +1e..+3e
    const float x0 = 3.5f + i * 10.0f + d;
    // Rectangle with left edge near a centre column, bottom edge near a centre row.
    const float y0 = 3.5f + d, x1 = x0 + 6.0f, y1 = y0 + 12.0f;
    hashColor(n++);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
    hashColor(n++);
    glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
  }
  // Shallow diagonal edges through centre rows, nudged by +-1/256 at one end.
  for (int i = 0; i < 8; ++i) {
    const float d = ((i & 1) ? 1 : -1) * (1 + i / 2) * e;
    const float y = 22.5f + i * 5.0f;
    hashColor(n++);
    glVertex2f(2.5f, y); glVertex2f(62.5f, y + 2.0f + d); glVertex2f(2.5f, y + 4.0f);
  }
  glEnd();
}

// A grid of tiny triangles seen through a rotated perspective camera (arbitrary window
// coordinates): shared edges stay watertight after transformation.
CONF_CASE(fill_perspective_mesh_arbitrary, "fill-rule", 96, 96) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 1.0, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.3, -2.2, 2.4, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
  glRotatef(17.0f, 0, 0, 1);
  glShadeModel(GL_FLAT);
  const int k = 24;
  unsigned n = 0;
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < k; ++i) {
      const float x0 = -1.0f + 2.0f * i / k, x1 = -1.0f + 2.0f * (i + 1) / k;
      const float y0 = -1.0f + 2.0f * j / k, y1 = -1.0f + 2.0f * (j + 1) / k;
      hashColor(n++);
      glVertex3f(x0, y0, 0); glVertex3f(x1, y0, 0); glVertex3f(x1, y1, 0);
      hashColor(n++);
      glVertex3f(x0, y0, 0); glVertex3f(x1, y1, 0); glVertex3f(x0, y1, 0);
    }
  }
  glEnd();
}

// tests/unit/WatertightTest.cpp — proves meshes are watertight (GL 1.5 §3.5.1, SPEC_NOTES 5.1):
// over 100,000 random triangles sharing edges and vertices, every covered pixel is hit exactly
// once — no pixel twice, no crack. Method: window coordinates (glOrtho), every triangle at the
// same z with GL_DEPTH_TEST/GL_LESS and its own flat colour, so a second hit fails the depth
// test and is still counted in fragmentsShaded; after gl_compatResetStats, fragmentsShaded
// must equal the number of pixels written (non-clear pixels), and for meshes tiling a
// pixel-aligned rectangle that number must be the rectangle's area exactly. Each pixel's colour
// names its triangle, whose (unsnapped) interior must contain the pixel centre within the
// snapping slack. Meshes: a jittered grid with random diagonals (~100k triangles), a fan of
// 20,480 thin triangles around an interior point, triangle strips in rows, and a jittered
// grid seen in perspective and clipped by the frustum sides, covering the whole viewport.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Context;
using gltest::Rng;

struct P2 {
  double x, y;
};

struct Mesh {
  std::vector<P2> v;
  std::vector<std::array<int, 3>> t;  // counter-clockwise; index = triangle id
};

double cross(P2 a, P2 b, P2 c) { return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y); }

// Positive orientation and thick enough that snapping (at most 1/512 px per coordinate)
// cannot flip it: the smallest altitude at least 0.05 px.
bool robust(const Mesh& m, int a, int b, int c, double minAltitude = 0.05) {
  const P2 A = m.v[size_t(a)], B = m.v[size_t(b)], C = m.v[size_t(c)];
  const double area2 = cross(A, B, C);
  if (area2 <= 0) return false;
  const double e = std::max({std::hypot(B.x - A.x, B.y - A.y), std::hypot(C.x - B.x, C.y - B.y),
                             std::hypot(A.x - C.x, A.y - C.y)});
  return area2 / e >= minAltitude;
}

void setIdColour(size_t id) { glColor4ub(GLubyte(id & 255), GLubyte((id >> 8) & 255), GLubyte((id >> 16) & 255), 255); }
size_t idOf(uint32_t px) { return size_t(gltest::channel(px, 0)) | size_t(gltest::channel(px, 1)) << 8 | size_t(gltest::channel(px, 2)) << 16; }

// A grid of (nx+1) x (ny+1) vertices over [x0,x1] x [y0,y1]: interior vertices jittered by up
// to ±0.45 of a cell (some then rounded to a multiple of 0.5 px, so that vertices on pixel
// centres and corners are common), boundary vertices jittered along their edge only, corners
// fixed. Jitter is halved where a cell cannot be split into two robust triangles.
// Each cell takes a random diagonal (the other one if that makes a thin triangle);
// `fixedDiagonal` forces p00-p11 in every cell.
// minAltitude is in the grid's own units (window pixels unless it is drawn through a transform).
Mesh jitteredGrid(Rng& rng, int nx, int ny, double x0, double y0, double x1, double y1, bool fixedDiagonal,
                  double roundFraction = 0.25, double minAltitude = 0.05) {
  const int cols = nx + 1, rows = ny + 1;
  const double cw = (x1 - x0) / nx, ch = (y1 - y0) / ny;
  std::vector<P2> off(size_t(cols) * rows, P2{0, 0});
  std::vector<char> roundIt(off.size(), 0);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const bool bx = i == 0 || i == nx, by = j == 0 || j == ny;
      P2& o = off[size_t(j) * cols + size_t(i)];
      if (!bx) o.x = rng.uniform(-0.45, 0.45) * cw;
      if (!by) o.y = rng.uniform(-0.45, 0.45) * ch;
      roundIt[size_t(j) * cols + size_t(i)] = !bx && !by && rng.uniform() < roundFraction;
    }
  std::vector<char> diag(size_t(nx) * ny);
  for (char& d : diag) d = char(rng.below(2));
  Mesh m;
  for (int attempt = 0; attempt < 30; ++attempt) {
    m.v.assign(off.size(), P2{0, 0});
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < cols; ++i) {
        const size_t k = size_t(j) * cols + size_t(i);
        P2 p{x0 + i * cw + off[k].x, y0 + j * ch + off[k].y};
        if (i == nx) p.x = x1;  // exactly on the rectangle
        if (j == ny) p.y = y1;
        if (roundIt[k]) p = {std::round(p.x * 2) / 2, std::round(p.y * 2) / 2};
        m.v[k] = p;
      }
    m.t.clear();
    bool allGood = true;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int p00 = j * cols + i, p10 = p00 + 1, p01 = p00 + cols, p11 = p01 + 1;
        const std::array<int, 3> a1{p00, p10, p11}, a2{p00, p11, p01};  // diagonal p00-p11
        const std::array<int, 3> b1{p00, p10, p01}, b2{p10, p11, p01};  // diagonal p10-p01
        const bool aOk = robust(m, p00, p10, p11, minAltitude) && robust(m, p00, p11, p01, minAltitude);
        const bool bOk = robust(m, p00, p10, p01, minAltitude) && robust(m, p10, p11, p01, minAltitude);
        const bool wantA = fixedDiagonal || diag[size_t(j) * nx + size_t(i)];
        if (wantA ? aOk : bOk) {
          m.t.push_back(wantA ? a1 : b1);
          m.t.push_back(wantA ? a2 : b2);
        } else if (!fixedDiagonal && (aOk || bOk)) {
          m.t.push_back(aOk ? a1 : b1);
          m.t.push_back(aOk ? a2 : b2);
        } else {
          allGood = false;
          for (int k : {p00, p10, p01, p11}) {
            off[size_t(k)].x *= 0.5;
            off[size_t(k)].y *= 0.5;
            roundIt[size_t(k)] = 0;
          }
        }
      }
    if (allGood) return m;
  }
  ADD_FAILURE() << "could not make a robust grid";
  return m;
}

class Watertight : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  void begin(int w, int h) {
    ctx = std::make_unique<Context>(w, h);
    ASSERT_TRUE(ctx->ok());
    gl_compatSetProfile(GetParam());
    gltest::windowOrtho(w, h);
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl_compatResetStats();
  }

  // The checks common to every mesh; `rect` (integer corners) is the tiled area, or null.
  void verify(const Mesh& m, const int* rect) {
    const GLCompatStats s = gltest::stats();
    const int w = ctx->width(), h = ctx->height();
    const auto img = ctx->read();
    long long drawn = 0, cracks = 0, outside = 0, misattributed = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const uint32_t p = img[size_t(y) * size_t(w) + size_t(x)];
        const bool in = rect && x >= rect[0] && x < rect[2] && y >= rect[1] && y < rect[3];
        if (!p) {
          if (in && ++cracks <= 5) ADD_FAILURE() << "crack at (" << x << "," << y << ")";
          continue;
        }
        ++drawn;
        if (rect && !in && ++outside <= 5) ADD_FAILURE() << "pixel outside the mesh at (" << x << "," << y << ")";
        // The colour names a triangle; its centre must be inside it (within snapping slack).
        const size_t id = idOf(p) - 1;
        if (id >= m.t.size()) {
          if (++misattributed <= 5) ADD_FAILURE() << "unknown colour at (" << x << "," << y << ")";
          continue;
        }
        const P2 c{x + 0.5, y + 0.5};
        const auto& t = m.t[id];
        for (int k = 0; k < 3; ++k) {
          const P2 a = m.v[size_t(t[size_t(k)])], b = m.v[size_t(t[size_t((k + 1) % 3)])];
          const double dist = cross(a, b, c) / std::hypot(b.x - a.x, b.y - a.y);  // > 0 inside
          if (dist < -0.01) {
            if (++misattributed <= 5)
              ADD_FAILURE() << "pixel (" << x << "," << y << ") drawn by triangle " << id << " lies " << -dist
                            << " px outside it";
            break;
          }
        }
      }
    EXPECT_EQ(cracks, 0);
    EXPECT_EQ(outside, 0);
    EXPECT_EQ(misattributed, 0);
    EXPECT_EQ(s.trianglesIn, m.t.size());
    // Every fragment shaded was written: no pixel was hit twice.
    EXPECT_EQ(s.fragmentsShaded, (unsigned long long)drawn) << "pixels hit more than once";
    EXPECT_EQ(s.fragmentsWritten, (unsigned long long)drawn);
    if (rect) {
      EXPECT_EQ(drawn, (long long)(rect[2] - rect[0]) * (rect[3] - rect[1])) << "the mesh has cracks";
    }
    EXPECT_TRUE(ctx->guardsIntact());
  }

  std::unique_ptr<Context> ctx;
};

TEST_P(Watertight, RandomPlanarMeshOfAHundredThousandTriangles) {
  begin(512, 512);
  const int rect[4] = {3, 5, 509, 507};
  Rng rng(1);
  const Mesh m = jitteredGrid(rng, 224, 224, rect[0], rect[1], rect[2], rect[3], false);
  ASSERT_GE(m.t.size(), 100000u);
  // Drawn in random order, each triangle from a random starting vertex and in either winding.
  std::vector<size_t> order(m.t.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[size_t(rng.below(int(i + 1)))]);
  glBegin(GL_TRIANGLES);
  for (size_t id : order) {
    const auto& t = m.t[id];
    const int s = rng.below(3);
    const bool reverse = rng.below(2) == 1;
    setIdColour(id + 1);
    for (int k = 0; k < 3; ++k) {
      const int idx = reverse ? (s + 3 - k) % 3 : (s + k) % 3;
      const P2 p = m.v[size_t(t[size_t(idx)])];
      glVertex3d(p.x, p.y, 0.0);
    }
  }
  glEnd();
  verify(m, rect);
}

TEST_P(Watertight, FanOfThinTrianglesAroundAnInteriorPoint) {
  const int rect[4] = {2, 3, 254, 253};
  // The centre on a pixel centre (shared by all 20,480 triangles) and at an arbitrary point.
  for (const P2 centre : {P2{128.5, 128.5}, P2{131.37, 117.81}}) {
    SCOPED_TRACE(centre.x);
    begin(256, 256);
    Rng rng(2);
    // Boundary points walk the rectangle counter-clockwise from its bottom-left corner, at
    // jittered positions along the perimeter; the four corners are vertices.
    const double wr = rect[2] - rect[0], hr = rect[3] - rect[1], per = 2 * (wr + hr);
    const int n = 20480;
    std::vector<double> s;
    for (int k = 0; k < n; ++k) s.push_back((k + 0.5 + rng.uniform(-0.3, 0.3)) * per / n);
    for (double c : {0.0, wr, wr + hr, 2 * wr + hr}) s.push_back(c);
    std::sort(s.begin(), s.end());
    Mesh m;
    m.v.push_back(centre);
    for (double d : s) {
      P2 p;
      if (d < wr) p = {rect[0] + d, double(rect[1])};
      else if (d < wr + hr) p = {double(rect[2]), rect[1] + (d - wr)};
      else if (d < 2 * wr + hr) p = {rect[2] - (d - wr - hr), double(rect[3])};
      else p = {double(rect[0]), rect[3] - (d - 2 * wr - hr)};
      m.v.push_back(p);
    }
    const int nb = int(m.v.size()) - 1;
    for (int k = 0; k < nb; ++k) m.t.push_back({0, 1 + k, 1 + (k + 1) % nb});
    ASSERT_GE(m.t.size(), 20000u);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2d(centre.x, centre.y);
    for (int k = 0; k <= nb; ++k) {
      // Triangle k - 1 is provoked by the vertex that ends it (§2.13.7: vertex i + 2).
      if (k >= 1) setIdColour(size_t(k));
      const P2 p = m.v[size_t(1 + k % nb)];
      glVertex2d(p.x, p.y);
    }
    glEnd();
    verify(m, rect);
  }
}

TEST_P(Watertight, TriangleStripsInRows) {
  begin(512, 512);
  const int rect[4] = {4, 6, 508, 506};
  Rng rng(3);
  const int nx = 200, ny = 80;
  // Strips split every cell along p00-p11 (b_i to t_i+1 below): the grid is made robust for it.
  const Mesh m = jitteredGrid(rng, nx, ny, rect[0], rect[1], rect[2], rect[3], true);
  ASSERT_EQ(m.t.size(), size_t(2 * nx * ny));
  // Row j is one strip t0, b0, t1, b1, ... (t the upper vertex line, b the lower). Strip
  // triangle n ends at strip vertex n + 2, which provokes it (§2.13.7); odd triangles swap
  // their first two vertices, so all are counter-clockwise: (t_i, b_i, t_i+1), (t_i+1, b_i, b_i+1).
  const int cols = nx + 1;
  Mesh strips;  // the same triangles, numbered in drawing order
  strips.v = m.v;
  for (int j = 0; j < ny; ++j) {
    std::vector<int> sv;
    for (int i = 0; i <= nx; ++i) {
      sv.push_back((j + 1) * cols + i);
      sv.push_back(j * cols + i);
    }
    glBegin(GL_TRIANGLE_STRIP);
    for (size_t v = 0; v < sv.size(); ++v) {
      if (v >= 2) {
        const size_t n = v - 2;
        strips.t.push_back(n % 2 == 0 ? std::array<int, 3>{sv[n], sv[n + 1], sv[n + 2]}
                                      : std::array<int, 3>{sv[n + 1], sv[n], sv[n + 2]});
        setIdColour(strips.t.size());  // id + 1 of the triangle just added
      }
      const P2 p = m.v[size_t(sv[v])];
      glVertex2d(p.x, p.y);
    }
    glEnd();
  }
  ASSERT_EQ(strips.t.size(), m.t.size());
  for (const auto& t : strips.t) ASSERT_TRUE(robust(strips, t[0], t[1], t[2]));
  verify(strips, rect);
}

TEST_P(Watertight, ClippedPerspectiveMeshCoversTheViewportOnce) {
  // A jittered grid on the plane z = 0 over [-4,4]^2, tilted 25° and turned 15°, 3 units in
  // front of the eye: it covers the whole viewport and every triangle near the border is cut
  // by a side plane. Depth varies here, so the test relies on fragmentsShaded alone.
  begin(256, 256);
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60, 1, 0.5, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(0, 0, -3);
  glRotated(-25, 1, 0, 0);
  glRotated(15, 0, 0, 1);
  Rng rng(4);
  // (A cell is 8/150 units, about 2 px at the far edge: altitudes of at least 0.002 units.)
  const Mesh m = jitteredGrid(rng, 150, 150, -4, -4, 4, 4, false, 0.0, 0.002);
  ASSERT_EQ(m.t.size(), 2u * 150 * 150);
  gl_compatResetStats();
  glBegin(GL_TRIANGLES);
  for (const auto& t : m.t) {
    glColor3d(rng.uniform(0.2, 1), rng.uniform(0.2, 1), rng.uniform(0.2, 1));
    for (int k : t) glVertex2d(m.v[size_t(k)].x, m.v[size_t(k)].y);
  }
  glEnd();
  const GLCompatStats s = gltest::stats();
  const auto img = ctx->read();
  long long drawn = 0;
  for (uint32_t p : img) drawn += p != 0;
  EXPECT_EQ(drawn, 256 * 256) << "cracks";
  EXPECT_EQ(s.fragmentsShaded, 256u * 256u) << "pixels hit more than once";
  EXPECT_GT(s.trianglesClipped, 100u);
  EXPECT_TRUE(ctx->guardsIntact());
}

INSTANTIATE_TEST_SUITE_P(Profiles, Watertight, gltest::kProfiles, gltest::profileName);

}  // namespace

// tests/unit/TexMapTest.cpp — the two-part texture mapping of gl_compat_texmap.h (Bier and
// Sloan's S and O mappings) on analytic shapes, through the public C API: the spherical mapping
// of a sphere from its centroid is exact (θ,φ), the planar mapping is affine, the cylindrical
// mapping gives angle/2π and height, the ISN of a cylinder, the reflected ray for a known eye,
// the box atlas (GL 1.5 §3.8.6), the half-space flip on a concave torus, the seam and pole
// fix of the indexed variant (copies, remap, capacity), and degenerate / invalid input.
#include <gtest/gtest.h>

#include <gl_compat_texmap.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace {

constexpr double kPi = std::numbers::pi;

struct Mesh {
  std::vector<float> pos, nrm;
  std::vector<unsigned> idx;
  size_t count() const { return pos.size() / 3; }
  void add(double x, double y, double z, double nx = 0, double ny = 0, double nz = 0) {
    pos.insert(pos.end(), {float(x), float(y), float(z)});
    nrm.insert(nrm.end(), {float(nx), float(ny), float(nz)});
  }
};

GLCompatTexMapParams defaults(GLCompatTexMapSurface s, GLCompatTexMapOMapping o) {
  GLCompatTexMapParams p;
  gl_compatTexMapDefaults(&p);
  p.surface = s;
  p.omap = o;
  return p;
}

void setAxisZ(GLCompatTexMapParams& p) {  // axis +z, θ = 0 along +x, θ = 90° along +y
  p.axis[0] = 0, p.axis[1] = 0, p.axis[2] = 1;
  p.reference[0] = 1, p.reference[1] = 0, p.reference[2] = 0;
}

std::vector<float> mapAll(const Mesh& m, const GLCompatTexMapParams& p,
                          GLCompatTexMapInfo* info = nullptr, bool withNormals = true) {
  std::vector<float> uv(2 * m.count(), -7.0f);
  EXPECT_EQ(gl_compatTexMap(m.pos.data(), withNormals ? m.nrm.data() : nullptr, m.count(), &p,
                            uv.data(), info),
            GL_COMPAT_TEXMAP_OK);
  return uv;
}

// u difference on the circle, in [-0.5, 0.5).
double circularDiff(double a, double b) {
  double d = std::fmod(a - b, 1.0);
  if (d < -0.5) d += 1.0;
  if (d >= 0.5) d -= 1.0;
  return d;
}

TEST(TexMap, DefaultsAreTheDocumentedOnes) {
  GLCompatTexMapParams p;
  gl_compatTexMapDefaults(&p);
  EXPECT_EQ(p.surface, GL_COMPAT_TEXMAP_SPHERE);
  EXPECT_EQ(p.omap, GL_COMPAT_TEXMAP_OBJECT_CENTROID);
  EXPECT_EQ(p.axis[1], 1.0f);
  EXPECT_EQ(p.reference[2], 1.0f);
  EXPECT_EQ(p.radius, 1.0f);
  EXPECT_EQ(p.extent[0], 1.0f);
  EXPECT_EQ(p.eye[2], 0.0f);
  EXPECT_TRUE(p.useMeshCentroid && p.flipHalfSpace && p.fixSeam);
  gl_compatTexMapDefaults(nullptr);  // ignored
}

// A sphere of radius 0.7 around c, mapped onto a sphere of radius 2 around c by rays from its
// centroid: u = θ/2π, v = 1 - φ/π exactly (to float precision), whatever the radii.
TEST(TexMap, SphereFromCentroidGivesExactThetaPhi) {
  const double c[3] = {1.0, -2.0, 3.0};
  Mesh m;
  std::vector<std::pair<double, double>> expect;
  for (int i = 0; i < 24; ++i)
    for (int j = 1; j < 12; ++j) {
      const double th = 2 * kPi * i / 24, ph = kPi * j / 12;
      m.add(c[0] + 0.7 * std::sin(ph) * std::cos(th), c[1] + 0.7 * std::sin(ph) * std::sin(th),
            c[2] + 0.7 * std::cos(ph));
      expect.push_back({th / (2 * kPi), 1.0 - ph / kPi});
    }
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_SPHERE, GL_COMPAT_TEXMAP_OBJECT_CENTROID);
  setAxisZ(p);
  for (int k = 0; k < 3; ++k) p.center[k] = p.centroid[k] = float(c[k]);
  p.radius = 2.0f;
  p.useMeshCentroid = 0;
  GLCompatTexMapInfo info{};
  const std::vector<float> uv = mapAll(m, p, &info, false);
  for (size_t i = 0; i < expect.size(); ++i) {
    EXPECT_NEAR(circularDiff(uv[2 * i], expect[i].first), 0.0, 1e-6) << i;
    EXPECT_NEAR(uv[2 * i + 1], expect[i].second, 1e-6) << i;
    EXPECT_GE(uv[2 * i], 0.0f);
    EXPECT_LT(uv[2 * i], 1.0f);
  }
  EXPECT_EQ(info.fallbacks, 0u);
  EXPECT_EQ(info.singular, 0u);

  // The mesh centroid of this symmetric grid is c (to float rounding): same result; and the
  // ISN (central projection) of a sphere around its centre is the same mapping.
  p.useMeshCentroid = 1;
  const std::vector<float> uv2 = mapAll(m, p, nullptr, false);
  p.omap = GL_COMPAT_TEXMAP_SURFACE_NORMAL;
  const std::vector<float> uv3 = mapAll(m, p, nullptr, false);
  for (size_t i = 0; i < uv.size(); ++i) {
    EXPECT_NEAR(circularDiff(uv2[i], uv[i]), 0.0, 1e-5) << i;
    EXPECT_NEAR(circularDiff(uv3[i], uv[i]), 0.0, 1e-6) << i;
  }
}

// Planar mapping in a tilted frame: (u,v) is the documented affine function of the position,
// so it commutes with affine combinations, and moving along the plane normal changes nothing.
TEST(TexMap, PlaneMappedPlanarlyIsAffine) {
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_PLANE, GL_COMPAT_TEXMAP_SURFACE_NORMAL);
  const float a[3] = {1.0f, 2.0f, 2.0f};  // |a| = 3
  const float r[3] = {0.0f, 0.0f, 5.0f};  // not perpendicular: orthogonalised
  for (int k = 0; k < 3; ++k) p.axis[k] = a[k], p.reference[k] = r[k];
  p.center[0] = 0.5f, p.center[1] = -1.0f, p.center[2] = 2.0f;
  p.extent[0] = 2.0f, p.extent[1] = 0.5f;
  // The frame by hand: z = a/3, x = r - (r·z)z normalised, y = z × x.
  const double z[3] = {1 / 3.0, 2 / 3.0, 2 / 3.0};
  const double rz = 5 * z[2];
  double x[3] = {-rz * z[0], -rz * z[1], 5 - rz * z[2]};
  const double xl = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  for (double& v : x) v /= xl;
  const double y[3] = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2],
                       z[0] * x[1] - z[1] * x[0]};
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> d(-3.0f, 3.0f);
  Mesh m;
  for (int i = 0; i < 200; ++i) m.add(d(rng), d(rng), d(rng), d(rng), d(rng), d(rng));
  const std::vector<float> uv = mapAll(m, p);
  for (size_t i = 0; i < m.count(); ++i) {
    double q[3];
    for (int k = 0; k < 3; ++k) q[k] = m.pos[3 * i + k] - p.center[k];
    const double lx = q[0] * x[0] + q[1] * x[1] + q[2] * x[2];
    const double ly = q[0] * y[0] + q[1] * y[1] + q[2] * y[2];
    EXPECT_NEAR(uv[2 * i], 0.5 + lx / 4.0, 1e-6);
    EXPECT_NEAR(uv[2 * i + 1], 0.5 + ly / 1.0, 1e-6);
  }
  // Affine: the midpoint of two points maps to the midpoint of their (u,v); a step along the
  // normal maps to the same (u,v).
  Mesh m2;
  m2.add(0.3, -1.2, 2.5);
  m2.add(-2.0, 0.7, 1.1);
  m2.add((0.3 - 2.0) / 2, (-1.2 + 0.7) / 2, (2.5 + 1.1) / 2);
  m2.add(0.3 + 1.5 * a[0], -1.2 + 1.5 * a[1], 2.5 + 1.5 * a[2]);
  const std::vector<float> w = mapAll(m2, p);
  EXPECT_NEAR(w[4], (w[0] + w[2]) / 2, 1e-6);
  EXPECT_NEAR(w[5], (w[1] + w[3]) / 2, 1e-6);
  EXPECT_NEAR(w[6], w[0], 1e-6);
  EXPECT_NEAR(w[7], w[1], 1e-6);
  // The object-normal O mapping with normals along the plane's normal is the same projection.
  for (size_t i = 0; i < m.count(); ++i)
    for (int k = 0; k < 3; ++k) m.nrm[3 * i + k] = (i % 2 ? -1.0f : 1.0f) * a[k];
  p.omap = GL_COMPAT_TEXMAP_OBJECT_NORMAL;
  const std::vector<float> uvn = mapAll(m, p);
  for (size_t i = 0; i < uv.size(); ++i) EXPECT_NEAR(uvn[i], uv[i], 1e-5) << i;
}

// Points on the cylinder of radius 1 around the z axis, the surface of height 1 centred at
// z = 0.5: u = angle/2π, v = height, by the ISN and by the (radial) object normal, onto a
// surface of another radius.
TEST(TexMap, CylinderMappedCylindricallyGivesAngleAndHeight) {
  Mesh m;
  std::vector<std::pair<double, double>> expect;
  for (int i = 0; i < 36; ++i)
    for (int j = 0; j <= 4; ++j) {
      const double th = 2 * kPi * (i + 0.25) / 36, h = j / 4.0;
      m.add(std::cos(th), std::sin(th), h, std::cos(th), std::sin(th), 0);
      expect.push_back({th / (2 * kPi), h});
    }
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_CYLINDER, GL_COMPAT_TEXMAP_SURFACE_NORMAL);
  setAxisZ(p);
  p.center[2] = 0.5f;
  p.extent[2] = 0.5f;
  for (GLCompatTexMapOMapping o :
       {GL_COMPAT_TEXMAP_SURFACE_NORMAL, GL_COMPAT_TEXMAP_OBJECT_NORMAL}) {
    for (float radius : {1.0f, 2.5f}) {
      p.omap = o;
      p.radius = radius;
      GLCompatTexMapInfo info{};
      const std::vector<float> uv = mapAll(m, p, &info);
      for (size_t i = 0; i < expect.size(); ++i) {
        EXPECT_NEAR(uv[2 * i], expect[i].first, 1e-6) << i << " omap " << o;
        EXPECT_NEAR(uv[2 * i + 1], expect[i].second, 1e-6) << i << " omap " << o;
      }
      EXPECT_EQ(info.fallbacks, 0u);
      EXPECT_EQ(info.flipped, 0u);
    }
  }
}

// The ISN of a cylinder: the radial projection perpendicular to the axis keeps p's angle and
// height wherever p is (inside, outside, off a cone) and never reads the normals.
TEST(TexMap, CylinderIsnIsTheRadialProjection) {
  Mesh m;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> ang(0.0, 2 * kPi), rad(0.05, 6.0), hgt(-2.0, 3.0);
  std::vector<std::pair<double, double>> expect;
  for (int i = 0; i < 300; ++i) {
    const double th = ang(rng), r = rad(rng), h = hgt(rng);
    m.add(std::cos(th) * r, std::sin(th) * r, h, NAN, INFINITY, 0);
    expect.push_back({th / (2 * kPi), 0.5 + h / 4.0});
  }
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_CYLINDER, GL_COMPAT_TEXMAP_SURFACE_NORMAL);
  setAxisZ(p);
  p.radius = 1.5f;
  p.extent[2] = 2.0f;
  GLCompatTexMapInfo info{};
  const std::vector<float> uv = mapAll(m, p, &info, false);
  const std::vector<float> uvn = mapAll(m, p, nullptr, true);  // garbage normals: ignored
  for (size_t i = 0; i < expect.size(); ++i) {
    EXPECT_NEAR(circularDiff(uv[2 * i], expect[i].first), 0.0, 1e-6) << i;
    EXPECT_NEAR(uv[2 * i + 1], expect[i].second, 1e-6) << i;
    EXPECT_EQ(uv[2 * i], uvn[2 * i]);
  }
  EXPECT_EQ(info.fallbacks + info.singular + info.invalidVertices, 0u);

  // A rotated frame: axis +y, reference +z, so θ = 0 along +z and 90° along z × ... = +x.
  GLCompatTexMapParams q = p;
  q.axis[0] = 0, q.axis[1] = 1, q.axis[2] = 0;
  q.reference[0] = 0, q.reference[1] = 0, q.reference[2] = 1;
  Mesh k;
  k.add(0, 0.3, 2);   // along +z: u = 0
  k.add(3, -0.4, 0);  // along +x: u = 0.25 (axis × reference = y × z = x)
  k.add(0, 1, -1);    // along -z: u = 0.5
  const std::vector<float> w = mapAll(k, q, nullptr, false);
  EXPECT_NEAR(w[0], 0.0, 1e-7);
  EXPECT_NEAR(w[1], 0.5 + 0.3 / 4.0, 1e-7);
  EXPECT_NEAR(w[2], 0.25, 1e-7);
  EXPECT_NEAR(w[3], 0.5 - 0.4 / 4.0, 1e-7);
  EXPECT_NEAR(w[4], 0.5, 1e-7);
}

// Reflected ray R = V - 2N(N·V) from a known eye: hand-computed hits on a cylinder and a sphere.
TEST(TexMap, ReflectedRayForAKnownEye) {
  const double s = std::sqrt(0.5);
  // (s,0,s) with normal (s,0,s) seen from (s,0,10): V = -z, R = +x, hits the radius-2 cylinder
  // at (2,0,s): u = 0, v = 0.5 + s/2. Likewise in y: R = +y, u = 0.25.
  Mesh m;
  m.add(s, 0, s, s, 0, s);
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_CYLINDER, GL_COMPAT_TEXMAP_REFLECTED_RAY);
  setAxisZ(p);
  p.radius = 2.0f;
  p.eye[0] = float(s), p.eye[2] = 10.0f;
  std::vector<float> uv = mapAll(m, p);
  EXPECT_NEAR(circularDiff(uv[0], 0.0), 0.0, 1e-6);
  EXPECT_NEAR(uv[1], 0.5 + s / 2, 1e-6);
  Mesh m2;
  m2.add(0, s, s, 0, s, s);
  p.eye[0] = 0, p.eye[1] = float(s);
  uv = mapAll(m2, p);
  EXPECT_NEAR(uv[0], 0.25, 1e-6);
  EXPECT_NEAR(uv[1], 0.5 + s / 2, 1e-6);

  // The origin with normal +z seen from (1,0,1): V = -(1,0,1)/√2, R = (-1,0,1)/√2, meets the
  // unit sphere at polar angle 45° on the -x side: u = 0.5, v = 0.75. A different eye gives
  // a different answer (the mapping reads the eye).
  Mesh m3;
  m3.add(0, 0, 0, 0, 0, 3);  // normals need not be unit
  GLCompatTexMapParams q = defaults(GL_COMPAT_TEXMAP_SPHERE, GL_COMPAT_TEXMAP_REFLECTED_RAY);
  setAxisZ(q);
  q.eye[0] = 1, q.eye[2] = 1;
  GLCompatTexMapInfo info{};
  uv = mapAll(m3, q, &info);
  EXPECT_NEAR(uv[0], 0.5, 1e-6);
  EXPECT_NEAR(uv[1], 0.75, 1e-6);
  EXPECT_EQ(info.flipped, 0u);  // never flipped
  q.eye[0] = 0, q.eye[1] = -1;
  uv = mapAll(m3, q);
  EXPECT_NEAR(uv[0], 0.25, 1e-6);  // R = (0,1,1)/√2
  EXPECT_NEAR(uv[1], 0.75, 1e-6);
}

// The box atlas: face by the major axis, (s,t) by the table of GL 1.5 §3.8.6, face f in cell
// (f % 3, f / 3) of a 3 x 2 grid.
TEST(TexMap, BoxUsesTheCubeMapFaceTable) {
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_BOX, GL_COMPAT_TEXMAP_SURFACE_NORMAL);
  setAxisZ(p);
  p.extent[0] = 2, p.extent[1] = 1, p.extent[2] = 1;
  Mesh m;
  // A point scaled to (1, 0.5, -0.5) on each face's major axis, in the face order +x..-z.
  const double pts[6][3] = {{2, 0.5, -0.5}, {-2, 0.5, -0.5}, {1, 1, -0.5},
                            {1, -1, -0.5},  {1, 0.5, 1},     {1, 0.5, -1}};
  for (const auto& q : pts) m.add(q[0], q[1], q[2]);
  // (sc, tc) of that table with (rx, ry, rz) the scaled point.
  const double sc[6] = {0.5, -0.5, 0.5, 0.5, 0.5, -0.5};
  const double tc[6] = {-0.5, -0.5, -0.5, 0.5, -0.5, -0.5};
  const std::vector<float> uv = mapAll(m, p, nullptr, false);
  for (int f = 0; f < 6; ++f) {
    EXPECT_NEAR(uv[2 * f], (f % 3 + (sc[f] + 1) / 2) / 3, 1e-6) << f;
    EXPECT_NEAR(uv[2 * f + 1], (f / 3 + (tc[f] + 1) / 2) / 2, 1e-6) << f;
  }
  // From the centroid (the box centre), a point inside meets the face its direction picks.
  Mesh in;
  in.add(0.2, 0.9, 0.1);  // scaled (0.1, 0.9, 0.1): face +y, ray to (0.22, 1, 0.11)
  p.omap = GL_COMPAT_TEXMAP_OBJECT_CENTROID;
  p.useMeshCentroid = 0;
  const std::vector<float> w = mapAll(in, p);
  EXPECT_NEAR(w[0], (2 + ((0.2 / 0.9 / 2) + 1) / 2) / 3, 1e-6);
  EXPECT_NEAR(w[1], (0 + ((0.1 / 0.9) + 1) / 2) / 2, 1e-6);
}

// The half-space flip on a concave object: the inner ring of a torus inside a cylinder has
// normals facing the axis. Unflipped, each ray crosses the axis and lands half a turn away;
// flipped, it lands at its own angle, like the outer ring and the ISN.
TEST(TexMap, HalfSpaceFlipFixesTheConcaveSide) {
  Mesh m;
  const int n = 24;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * (i + 0.5) / n;
    m.add(1.5 * std::cos(a), 1.5 * std::sin(a), 0.1, -std::cos(a), -std::sin(a), 0);  // inner
    m.add(2.5 * std::cos(a), 2.5 * std::sin(a), 0.1, std::cos(a), std::sin(a), 0);    // outer
  }
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_CYLINDER, GL_COMPAT_TEXMAP_OBJECT_NORMAL);
  setAxisZ(p);
  p.radius = 3.0f;
  GLCompatTexMapInfo on{}, off{};
  const std::vector<float> flipped = mapAll(m, p, &on);
  p.flipHalfSpace = 0;
  const std::vector<float> plain = mapAll(m, p, &off);
  for (int i = 0; i < n; ++i) {
    const double a = (i + 0.5) / n;
    EXPECT_NEAR(circularDiff(flipped[4 * i], a), 0.0, 1e-6) << i;          // inner, flipped
    EXPECT_NEAR(circularDiff(plain[4 * i], a + 0.5), 0.0, 1e-6) << i;      // inner, far side
    EXPECT_NEAR(circularDiff(flipped[4 * i + 2], a), 0.0, 1e-6) << i;      // outer: untouched
    EXPECT_NEAR(circularDiff(plain[4 * i + 2], a), 0.0, 1e-6) << i;
  }
  EXPECT_EQ(on.flipped, size_t(n));
  EXPECT_EQ(off.flipped, 0u);

  // A plane: p above it with a normal leaning away never meets it (ISN fallback); flipped, the
  // ray goes down along -n: from (0,0,1) along -(0.6,0,0.8) it meets z = 0 at x = -0.75.
  Mesh q;
  q.add(0, 0, 1, 0.6, 0, 0.8);
  GLCompatTexMapParams pl = defaults(GL_COMPAT_TEXMAP_PLANE, GL_COMPAT_TEXMAP_OBJECT_NORMAL);
  setAxisZ(pl);
  GLCompatTexMapInfo a{}, b{};
  std::vector<float> uv = mapAll(q, pl, &a);
  EXPECT_NEAR(uv[0], 0.5 - 0.75 / 2, 1e-6);
  EXPECT_EQ(a.flipped, 1u);
  pl.flipHalfSpace = 0;
  uv = mapAll(q, pl, &b);
  EXPECT_NEAR(uv[0], 0.5, 1e-6);  // the ISN: straight down
  EXPECT_EQ(b.fallbacks, 1u);
}

// A band of a cylinder whose ring shares the seam vertex (u = 0 at θ = 0): the two triangles
// that close the ring straddle the seam.
Mesh cylinderBand(int n) {
  Mesh m;
  for (int ring = 0; ring < 2; ++ring)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      m.add(std::cos(a), std::sin(a), ring);
    }
  for (int i = 0; i < n; ++i) {
    const unsigned a = i, b = (i + 1) % n, c = n + i, d = n + (i + 1) % n;
    m.idx.insert(m.idx.end(), {a, b, d, a, d, c});
  }
  return m;
}

double triangleSpread(const std::vector<float>& uv, const unsigned* t) {
  const float u[3] = {uv[2 * t[0]], uv[2 * t[1]], uv[2 * t[2]]};
  return *std::max_element(u, u + 3) - *std::min_element(u, u + 3);
}

TEST(TexMap, SeamFixUnwrapsTrianglesThatStraddleTheSeam) {
  const int n = 16;
  const Mesh m = cylinderBand(n);
  const size_t tris = m.idx.size() / 3;
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_CYLINDER, GL_COMPAT_TEXMAP_SURFACE_NORMAL);
  setAxisZ(p);
  const size_t cap = GL_COMPAT_TEXMAP_MAX_UV_COUNT(m.count(), tris);
  std::vector<float> uv(2 * cap, -1.0f);
  std::vector<unsigned> remap(cap, 999u), out(m.idx.size());
  size_t uvCount = 0;
  GLCompatTexMapInfo info{};
  ASSERT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, m.count(), m.idx.data(), tris, &p,
                                   uv.data(), cap, remap.data(), out.data(), &uvCount, &info),
            GL_COMPAT_TEXMAP_OK);
  // One copy of each θ = 0 vertex (bottom 0, top n), with u = 1, shared by both triangles.
  EXPECT_EQ(uvCount, m.count() + 2);
  EXPECT_EQ(info.duplicated, 2u);
  EXPECT_EQ(info.seamTriangles, 2u);
  EXPECT_EQ(remap[m.count()], 0u);
  EXPECT_EQ(remap[m.count() + 1], unsigned(n));
  EXPECT_EQ(uv[2 * m.count()], 1.0f);
  EXPECT_EQ(uv[2 * m.count() + 1], uv[1]);  // v unchanged
  for (size_t i = 0; i < m.count(); ++i) EXPECT_EQ(remap[i], i);
  for (size_t t = 0; t < tris; ++t) {
    EXPECT_LT(triangleSpread(uv, &out[3 * t]), 0.5) << t;
    EXPECT_LE(triangleSpread(uv, &out[3 * t]), 1.0 / n + 1e-6) << t;
    for (int k = 0; k < 3; ++k)  // the copies are of the same vertex
      EXPECT_EQ(remap[out[3 * t + k]], m.idx[3 * t + k]);
  }
  // Without the fix those two triangles span almost the whole texture.
  std::vector<float> raw(2 * m.count());
  ASSERT_EQ(gl_compatTexMap(m.pos.data(), nullptr, m.count(), &p, raw.data(), nullptr),
            GL_COMPAT_TEXMAP_OK);
  int wide = 0;
  for (size_t t = 0; t < tris; ++t) wide += triangleSpread(raw, &m.idx[3 * t]) > 0.5;
  EXPECT_EQ(wide, 2);
  // The first vertexCount (u,v) are those of the per-vertex call.
  for (size_t i = 0; i < raw.size(); ++i) EXPECT_EQ(uv[i], raw[i]);

  // fixSeam = 0: no copies, the indices come back unchanged.
  p.fixSeam = 0;
  ASSERT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, m.count(), m.idx.data(), tris, &p,
                                   uv.data(), cap, nullptr, out.data(), &uvCount, nullptr),
            GL_COMPAT_TEXMAP_OK);
  EXPECT_EQ(uvCount, m.count());
  EXPECT_EQ(out, m.idx);
}

// The header's example: corners at u = 0.95, 0.02, 0.97 become 0.95, 1.02, 0.97 (the corner
// after the widest circular gap moves by +1); a triangle already on one side is left alone.
TEST(TexMap, SeamFixPlacesCornersOnTheShortestArc) {
  Mesh m;
  for (double u : {0.95, 0.02, 0.97, 0.10, 0.30, 0.20})
    m.add(std::cos(2 * kPi * u), std::sin(2 * kPi * u), 0);
  m.idx = {0, 1, 2, 3, 4, 5};
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_CYLINDER, GL_COMPAT_TEXMAP_SURFACE_NORMAL);
  setAxisZ(p);
  std::vector<float> uv(2 * 12);
  std::vector<unsigned> remap(12), out(6);
  size_t count = 0;
  GLCompatTexMapInfo info{};
  ASSERT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, 6, m.idx.data(), 2, &p, uv.data(), 12,
                                   remap.data(), out.data(), &count, &info),
            GL_COMPAT_TEXMAP_OK);
  EXPECT_EQ(count, 7u);
  EXPECT_EQ(info.seamTriangles, 1u);
  EXPECT_EQ(out[0], 0u);
  EXPECT_EQ(out[1], 6u);
  EXPECT_EQ(remap[6], 1u);
  EXPECT_EQ(out[2], 2u);
  EXPECT_NEAR(uv[2 * 6], 1.02, 1e-6);
  EXPECT_NEAR(uv[2 * 0], 0.95, 1e-6);
  EXPECT_NEAR(uv[2 * 2], 0.97, 1e-6);
  EXPECT_EQ(std::vector<unsigned>(out.begin() + 3, out.end()), (std::vector<unsigned>{3, 4, 5}));
}

TEST(TexMap, SeamFixSizeQueryCapacityAndInPlace) {
  const Mesh m = cylinderBand(8);
  const size_t tris = m.idx.size() / 3;
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_CYLINDER, GL_COMPAT_TEXMAP_SURFACE_NORMAL);
  setAxisZ(p);
  size_t needed = 0;
  EXPECT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, m.count(), m.idx.data(), tris, &p,
                                   nullptr, 0, nullptr, nullptr, &needed, nullptr),
            GL_COMPAT_TEXMAP_CAPACITY);
  EXPECT_EQ(needed, m.count() + 2);
  // One short: CAPACITY again, and nothing written.
  std::vector<float> uv(2 * needed, -3.0f);
  std::vector<unsigned> idx = m.idx;
  size_t got = 0;
  EXPECT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, m.count(), idx.data(), tris, &p,
                                   uv.data(), needed - 1, nullptr, idx.data(), &got, nullptr),
            GL_COMPAT_TEXMAP_CAPACITY);
  EXPECT_EQ(got, needed);
  EXPECT_TRUE(std::all_of(uv.begin(), uv.end(), [](float v) { return v == -3.0f; }));
  EXPECT_EQ(idx, m.idx);
  // Exactly enough, in place.
  ASSERT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, m.count(), idx.data(), tris, &p,
                                   uv.data(), needed, nullptr, idx.data(), &got, nullptr),
            GL_COMPAT_TEXMAP_OK);
  for (size_t t = 0; t < tris; ++t) EXPECT_LT(triangleSpread(uv, &idx[3 * t]), 0.5);
  EXPECT_NE(idx, m.idx);
}

// A UV sphere with one vertex per pole and a shared seam meridian: every triangle is unwrapped
// (|Δu| < 0.5), and each pole corner takes the mean u of its triangle's other corners.
TEST(TexMap, SeamFixOnASphereFillsThePoles) {
  const int slices = 12, stacks = 6;
  Mesh m;
  m.add(0, 0, 1);  // north pole, 0
  for (int j = 1; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const double th = 2 * kPi * i / slices, ph = kPi * j / stacks;
      m.add(std::sin(ph) * std::cos(th), std::sin(ph) * std::sin(th), std::cos(ph));
    }
  const unsigned south = unsigned(m.count());
  m.add(0, 0, -1);
  auto ring = [&](int j, int i) { return unsigned(1 + (j - 1) * slices + (i % slices)); };
  for (int i = 0; i < slices; ++i) {
    m.idx.insert(m.idx.end(), {0u, ring(1, i), ring(1, i + 1)});
    m.idx.insert(m.idx.end(), {south, ring(stacks - 1, i + 1), ring(stacks - 1, i)});
    for (int j = 1; j < stacks - 1; ++j)
      m.idx.insert(m.idx.end(), {ring(j, i), ring(j + 1, i), ring(j + 1, i + 1), ring(j, i),
                                 ring(j + 1, i + 1), ring(j, i + 1)});
  }
  const size_t tris = m.idx.size() / 3;
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_SPHERE, GL_COMPAT_TEXMAP_OBJECT_CENTROID);
  setAxisZ(p);
  const size_t cap = GL_COMPAT_TEXMAP_MAX_UV_COUNT(m.count(), tris);
  std::vector<float> uv(2 * cap);
  std::vector<unsigned> remap(cap), out(m.idx.size());
  size_t uvCount = 0;
  GLCompatTexMapInfo info{};
  ASSERT_EQ(gl_compatTexMapIndexed(m.pos.data(), m.nrm.data(), m.count(), m.idx.data(), tris,
                                   &p, uv.data(), cap, remap.data(), out.data(), &uvCount, &info),
            GL_COMPAT_TEXMAP_OK);
  EXPECT_EQ(info.singular, 2u);
  EXPECT_EQ(info.poleCorners, size_t(2 * slices));
  EXPECT_GT(info.seamTriangles, 0u);
  EXPECT_EQ(uv[1], 1.0f);                 // north pole v
  EXPECT_EQ(uv[2 * south + 1], 0.0f);     // south pole v
  for (size_t t = 0; t < tris; ++t) {
    const unsigned* c = &out[3 * t];
    EXPECT_LT(triangleSpread(uv, c), 0.5) << t;
    for (int k = 0; k < 3; ++k) {
      const unsigned src = remap[c[k]];
      EXPECT_EQ(src, m.idx[3 * t + k]);
      if (src == 0 || src == south) {  // the pole: mean of the other two
        const float a = uv[2 * c[(k + 1) % 3]], b = uv[2 * c[(k + 2) % 3]];
        EXPECT_NEAR(uv[2 * c[k]], (a + b) / 2, 1e-6) << t;
      }
    }
  }
}

TEST(TexMap, DegenerateInputIsDefinedAndFinite) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Mesh m;
  m.add(nan, 0, 0, 0, 0, 1);        // 0: NaN position -> (0,0), invalid
  m.add(1, 2, 3, 0, 0, 0);          // 1: zero normal -> ISN fallback
  m.add(0, 0, 0, 0, 0, 1);          // 2: at the sphere's centre: ISN is singular
  m.add(1, 1, 1, inf, 0, 0);        // 3: infinite normal -> fallback
  m.add(1e30, -1e30, 1e30, 1, 1, 1);// 4: huge but finite
  m.add(0, 0, 5, nan, 1, 0);        // 5: NaN normal, on the axis
  for (GLCompatTexMapSurface s : {GL_COMPAT_TEXMAP_PLANE, GL_COMPAT_TEXMAP_CYLINDER,
                                  GL_COMPAT_TEXMAP_SPHERE, GL_COMPAT_TEXMAP_BOX})
    for (GLCompatTexMapOMapping o :
         {GL_COMPAT_TEXMAP_REFLECTED_RAY, GL_COMPAT_TEXMAP_OBJECT_NORMAL,
          GL_COMPAT_TEXMAP_OBJECT_CENTROID, GL_COMPAT_TEXMAP_SURFACE_NORMAL}) {
      GLCompatTexMapParams p = defaults(s, o);
      setAxisZ(p);
      p.eye[0] = 1, p.eye[1] = 2, p.eye[2] = 3;  // on vertex 1: V = 0
      GLCompatTexMapInfo info{};
      const std::vector<float> uv = mapAll(m, p, &info);
      for (float v : uv) EXPECT_TRUE(std::isfinite(v)) << s << " " << o;
      EXPECT_EQ(uv[0], 0.0f);
      EXPECT_EQ(uv[1], 0.0f);
      EXPECT_GE(info.invalidVertices, 1u);
      if (o == GL_COMPAT_TEXMAP_OBJECT_NORMAL || o == GL_COMPAT_TEXMAP_REFLECTED_RAY) {
        EXPECT_GE(info.fallbacks, 3u) << s << " " << o;  // vertices 1, 3, 5
      }
    }
  // The centre of a sphere under the ISN: north pole, u = 0, singular.
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_SPHERE, GL_COMPAT_TEXMAP_SURFACE_NORMAL);
  setAxisZ(p);
  GLCompatTexMapInfo info{};
  std::vector<float> uv = mapAll(m, p, &info, false);
  EXPECT_EQ(uv[4], 0.0f);
  EXPECT_EQ(uv[5], 1.0f);
  EXPECT_EQ(info.singular, 2u);  // the centre and the point on the axis (north pole)
  // A point on the cylinder's axis: u = 0, v from its height.
  p.surface = GL_COMPAT_TEXMAP_CYLINDER;
  p.extent[2] = 10.0f;
  uv = mapAll(m, p, &info, false);
  EXPECT_EQ(uv[10], 0.0f);
  EXPECT_FLOAT_EQ(uv[11], 0.5f + 5.0f / 20.0f);
  // A reference parallel to the axis: the world axis least aligned with it (x) instead.
  GLCompatTexMapParams r = p;
  r.reference[0] = 0, r.reference[2] = -4;
  const std::vector<float> uvr = mapAll(m, r, nullptr, false);
  EXPECT_EQ(uvr, uv);
  // Count 0 touches nothing, even with NULL arrays.
  EXPECT_EQ(gl_compatTexMap(nullptr, nullptr, 0, &p, nullptr, nullptr), GL_COMPAT_TEXMAP_OK);
}

// Random bit patterns (NaN, Inf, denormals, huge) as positions, normals and an eye, through
// every S x O combination and the indexed seam fix: every (u,v) is finite, every index valid.
TEST(TexMap, RandomBitsNeverGiveNaN) {
  std::mt19937 rng(17);
  auto randomFloat = [&]() {
    if (rng() % 4 == 0) {  // a quarter are arbitrary bit patterns
      uint32_t bits = rng();
      float f;
      std::memcpy(&f, &bits, sizeof f);
      return f;
    }
    return std::uniform_real_distribution<float>(-3.0f, 3.0f)(rng);
  };
  Mesh m;
  for (int i = 0; i < 600; ++i)
    m.add(randomFloat(), randomFloat(), randomFloat(), randomFloat(), randomFloat(), randomFloat());
  for (int i = 0; i < 900; ++i) m.idx.push_back(unsigned(rng() % m.count()));
  for (int s = 0; s < 4; ++s)
    for (int o = 0; o < 4; ++o) {
      GLCompatTexMapParams p = defaults(GLCompatTexMapSurface(s), GLCompatTexMapOMapping(o));
      p.eye[0] = 0.5f;
      p.useMeshCentroid = int(rng() % 2);
      const size_t cap = GL_COMPAT_TEXMAP_MAX_UV_COUNT(m.count(), m.idx.size() / 3);
      std::vector<float> uv(2 * cap);
      std::vector<unsigned> remap(cap), out(m.idx.size());
      size_t count = 0;
      ASSERT_EQ(gl_compatTexMapIndexed(m.pos.data(), m.nrm.data(), m.count(), m.idx.data(),
                                       m.idx.size() / 3, &p, uv.data(), cap, remap.data(),
                                       out.data(), &count, nullptr),
                GL_COMPAT_TEXMAP_OK);
      ASSERT_LE(count, cap);
      for (size_t i = 0; i < 2 * count; ++i) ASSERT_TRUE(std::isfinite(uv[i])) << s << o << i;
      for (size_t i = 0; i < out.size(); ++i) {
        ASSERT_LT(out[i], count);
        ASSERT_EQ(remap[out[i]], m.idx[i]);
      }
    }
}

TEST(TexMap, InvalidArgumentsWriteNothing) {
  Mesh m;
  m.add(1, 0, 0, 1, 0, 0);
  std::vector<float> uv(2, -5.0f);
  auto status = [&](const GLCompatTexMapParams* p, const float* normals = nullptr) {
    return gl_compatTexMap(m.pos.data(), normals, 1, p, uv.data(), nullptr);
  };
  GLCompatTexMapParams good = defaults(GL_COMPAT_TEXMAP_SPHERE, GL_COMPAT_TEXMAP_SURFACE_NORMAL);
  EXPECT_EQ(status(nullptr), GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  GLCompatTexMapParams p = good;
  p.surface = static_cast<GLCompatTexMapSurface>(7);
  EXPECT_EQ(status(&p), GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  p = good;
  p.omap = static_cast<GLCompatTexMapOMapping>(-1);
  EXPECT_EQ(status(&p), GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  p = good;
  p.radius = 0.0f;
  EXPECT_EQ(status(&p), GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  p = good;
  p.axis[0] = p.axis[1] = p.axis[2] = 0.0f;
  EXPECT_EQ(status(&p), GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  p = good;
  p.center[1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(status(&p), GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  p = good;
  p.surface = GL_COMPAT_TEXMAP_BOX;
  p.extent[2] = -1.0f;
  EXPECT_EQ(status(&p), GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  p = good;
  p.omap = GL_COMPAT_TEXMAP_OBJECT_NORMAL;  // needs normals
  EXPECT_EQ(status(&p), GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  p.omap = GL_COMPAT_TEXMAP_REFLECTED_RAY;
  p.eye[0] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(status(&p, m.nrm.data()), GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  EXPECT_EQ(gl_compatTexMap(m.pos.data(), nullptr, 1, &good, nullptr, nullptr),
            GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  EXPECT_EQ(uv[0], -5.0f);
  EXPECT_EQ(uv[1], -5.0f);
  // The radius is not used by the plane: any value passes there.
  p = good;
  p.surface = GL_COMPAT_TEXMAP_PLANE;
  p.radius = -1.0f;
  EXPECT_EQ(status(&p), GL_COMPAT_TEXMAP_OK);
  EXPECT_NE(uv[0], -5.0f);
  uv.assign(2, -5.0f);

  // Indexed: an index out of range, or no uvCount_out.
  const unsigned bad[3] = {0, 0, 1};
  unsigned out[3] = {7, 7, 7};
  size_t count = 42;
  EXPECT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, 1, bad, 1, &good, uv.data(), 4,
                                   nullptr, out, &count, nullptr),
            GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  EXPECT_EQ(count, 42u);
  EXPECT_EQ(out[0], 7u);
  const unsigned ok[3] = {0, 0, 0};
  EXPECT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, 1, ok, 1, &good, uv.data(), 4,
                                   nullptr, out, nullptr, nullptr),
            GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  EXPECT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, 1, nullptr, 1, &good, uv.data(), 4,
                                   nullptr, out, &count, nullptr),
            GL_COMPAT_TEXMAP_INVALID_ARGUMENT);
  EXPECT_EQ(uv[0], -5.0f);
}

// More vertices than one internal block: the mesh centroid is of the whole mesh, as the
// indexed variant (which maps all vertices at once) computes it.
TEST(TexMap, MeshCentroidCoversEveryVertex) {
  Mesh m;
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> d(-1.0f, 1.0f);
  for (int i = 0; i < 1000; ++i) m.add(d(rng) + (i < 300 ? 3.0f : 0.0f), d(rng), d(rng));
  GLCompatTexMapParams p = defaults(GL_COMPAT_TEXMAP_SPHERE, GL_COMPAT_TEXMAP_OBJECT_CENTROID);
  p.fixSeam = 0;
  const std::vector<float> uv = mapAll(m, p, nullptr, false);
  std::vector<float> uv2(2 * m.count());
  size_t count = 0;
  ASSERT_EQ(gl_compatTexMapIndexed(m.pos.data(), nullptr, m.count(), nullptr, 0, &p, uv2.data(),
                                   m.count(), nullptr, nullptr, &count, nullptr),
            GL_COMPAT_TEXMAP_OK);
  EXPECT_EQ(count, m.count());
  EXPECT_EQ(uv, uv2);
  // And it is the centroid: an explicit one equal to the mean gives the same (u,v).
  double mean[3] = {0, 0, 0};
  for (size_t i = 0; i < m.count(); ++i)
    for (int k = 0; k < 3; ++k) mean[k] += m.pos[3 * i + k] / double(m.count());
  p.useMeshCentroid = 0;
  for (int k = 0; k < 3; ++k) p.centroid[k] = float(mean[k]);
  const std::vector<float> uv3 = mapAll(m, p, nullptr, false);
  for (size_t i = 0; i < uv.size(); ++i) EXPECT_NEAR(circularDiff(uv3[i], uv[i]), 0.0, 1e-3);
}

}  // namespace

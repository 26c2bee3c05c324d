// src/glut/GlutShapes.cpp — glutSolid*/glutWire* sphere, cone, cylinder, torus, cube and the
// platonic solids. Each emits the vertices and normals freeglut 3 emits, in its order, so a
// program matches the reference running the same GLUT code:
//  - polyhedra: one normal per face; solids as GL_TRIANGLES (quads split (0,1,2)(0,2,3),
//    pentagons (0,1,2)(0,2,4)(4,2,3)), wire as one GL_LINE_LOOP per face;
//  - round shapes: unique vertices on sin/cos tables (float, the last entry repeating the first),
//    solids as one GL_TRIANGLE_STRIP per stack (per side for the torus), wire as line strips or
//    lines along one axis and line loops along the other.
// Drawn in immediate mode rather than freeglut's client arrays: the primitives are the same and
// the program's vertex-array state is left alone. Solids need only triangles; wire shapes need
// lines, which draw once the core implements them.
#include <cmath>
#include <cstdint>
#include <vector>

#include "GlutState.h"

namespace gl_compat::glut {
namespace {

struct Mesh {
  std::vector<float> v, n;  // xyz per vertex
  void add(float x, float y, float z, float nx, float ny, float nz) {
    v.insert(v.end(), {x, y, z});
    n.insert(n.end(), {nx, ny, nz});
  }
  void emit(GLenum mode, const std::vector<uint32_t>& idx, size_t first, size_t count) const {
    glBegin(mode);
    for (size_t i = first; i < first + count && i < idx.size(); ++i) {
      const size_t k = size_t(idx[i]) * 3;
      if (k + 2 >= v.size()) continue;
      glNormal3fv(&n[k]);
      glVertex3fv(&v[k]);
    }
    glEnd();
  }
};

// n samples around a circle (half circle: 0..π), plus the first repeated; a negative n runs
// the other way.
void circleTable(std::vector<float>& s, std::vector<float>& c, int n, bool half) {
  const int size = std::abs(n);
  const float angle = (half ? 1.0f : 2.0f) * float(M_PI) / float(n == 0 ? 1 : n);
  s.assign(size_t(size) + 1, 0.0f);
  c.assign(size_t(size) + 1, 1.0f);
  for (int i = 1; i < size; ++i) {
    s[size_t(i)] = float(std::sin(angle * float(i)));
    c[size_t(i)] = float(std::cos(angle * float(i)));
  }
  if (half) {
    s[size_t(size)] = 0.0f;
    c[size_t(size)] = -1.0f;
  } else {
    s[size_t(size)] = s[0];
    c[size_t(size)] = c[0];
  }
}

// Bounds: the shapes index with 16-bit values in freeglut; here an absurd subdivision is
// refused before it allocates gigabytes.
bool sane(int a, int b) { return a > 0 && b > 0 && int64_t(a) * int64_t(b) <= 4 * 1024 * 1024; }

void sphere(float radius, int slices, int stacks, bool wire) {
  if (slices == 0 || stacks < 2 || !sane(slices, stacks)) return;
  std::vector<float> s1, c1, s2, c2;
  circleTable(s1, c1, -slices, false);
  circleTable(s2, c2, stacks, true);
  Mesh m;
  m.add(0, 0, radius, 0, 0, 1);
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const float x = c1[size_t(j)] * s2[size_t(i)], y = s1[size_t(j)] * s2[size_t(i)], z = c2[size_t(i)];
      m.add(x * radius, y * radius, z * radius, x, y, z);
    }
  m.add(0, 0, -radius, 0, 0, -1);
  const uint32_t last = uint32_t(m.v.size() / 3 - 1);
  std::vector<uint32_t> idx;
  if (wire) {
    for (int i = 0; i < slices; ++i) {  // one strip per slice, pole to pole
      idx.clear();
      idx.push_back(0);
      for (int j = 0; j < stacks - 1; ++j) idx.push_back(uint32_t(1 + i + j * slices));
      idx.push_back(last);
      m.emit(GL_LINE_STRIP, idx, 0, idx.size());
    }
    for (int i = 0; i < stacks - 1; ++i) {  // one loop per stack
      idx.clear();
      for (int j = 0; j < slices; ++j) idx.push_back(uint32_t(1 + i * slices + j));
      m.emit(GL_LINE_LOOP, idx, 0, idx.size());
    }
    return;
  }
  // Top stack, middle stacks, bottom stack: one strip each.
  for (int j = 0; j < slices; ++j) idx.insert(idx.end(), {uint32_t(j + 1), 0u});
  idx.insert(idx.end(), {1u, 0u});
  for (int i = 0; i < stacks - 2; ++i) {
    const uint32_t off = uint32_t(1 + i * slices);
    for (int j = 0; j < slices; ++j) idx.insert(idx.end(), {off + uint32_t(j + slices), off + uint32_t(j)});
    idx.insert(idx.end(), {off + uint32_t(slices), off});
  }
  const uint32_t off = uint32_t(1 + (stacks - 2) * slices);
  for (int j = 0; j < slices; ++j) idx.insert(idx.end(), {last, off + uint32_t(j)});
  idx.insert(idx.end(), {last, off});
  const size_t per = size_t(slices + 1) * 2;
  for (int i = 0; i < stacks; ++i) m.emit(GL_TRIANGLE_STRIP, idx, size_t(i) * per, per);
}

void cone(float base, float height, int slices, int stacks, bool wire) {
  if (slices == 0 || stacks < 1 || !sane(slices, stacks)) return;
  std::vector<float> s, c;
  circleTable(s, c, -slices, false);
  const float zStep = height / float(stacks), rStep = base / float(stacks);
  const float len = float(std::sqrt(double(height) * height + double(base) * base));
  const float cosn = len > 0 ? height / len : 0, sinn = len > 0 ? base / len : 0;
  Mesh m;
  float z = 0, r = base;
  m.add(0, 0, z, 0, 0, -1);
  for (int j = 0; j < slices; ++j) m.add(c[size_t(j)] * r, s[size_t(j)] * r, z, 0, 0, -1);
  for (int i = 0; i < stacks + 1; ++i) {
    for (int j = 0; j < slices; ++j)
      m.add(c[size_t(j)] * r, s[size_t(j)] * r, z, c[size_t(j)] * cosn, s[size_t(j)] * cosn, sinn);
    z += zStep;
    r -= rStep;
  }
  std::vector<uint32_t> idx;
  if (wire) {
    for (int i = 0; i < slices; ++i)
      idx.insert(idx.end(), {uint32_t(1 + i + slices), uint32_t(1 + i + (stacks + 1) * slices)});
    m.emit(GL_LINES, idx, 0, idx.size());
    for (int i = 0; i < stacks; ++i) {
      idx.clear();
      for (int j = 0; j < slices; ++j) idx.push_back(uint32_t(1 + (i + 1) * slices + j));
      m.emit(GL_LINE_LOOP, idx, 0, idx.size());
    }
    return;
  }
  for (int j = 0; j < slices; ++j) idx.insert(idx.end(), {0u, uint32_t(j + 1)});
  idx.insert(idx.end(), {0u, 1u});
  for (int i = 0; i < stacks; ++i) {
    const uint32_t off = uint32_t(1 + (i + 1) * slices);
    for (int j = 0; j < slices; ++j) idx.insert(idx.end(), {off + uint32_t(j), off + uint32_t(j + slices)});
    idx.insert(idx.end(), {off, off + uint32_t(slices)});
  }
  const size_t per = size_t(slices + 1) * 2;
  for (int i = 0; i < stacks + 1; ++i) m.emit(GL_TRIANGLE_STRIP, idx, size_t(i) * per, per);
}

void cylinder(float radius, float height, int slices, int stacks, bool wire) {
  if (slices == 0 || stacks < 1 || !sane(slices, stacks)) return;
  std::vector<float> s, c;
  circleTable(s, c, -slices, false);
  const float zStep = height / float(stacks);
  Mesh m;
  float z = 0;
  m.add(0, 0, 0, 0, 0, -1);
  for (int j = 0; j < slices; ++j) m.add(c[size_t(j)] * radius, s[size_t(j)] * radius, z, 0, 0, -1);
  for (int i = 0; i < stacks + 1; ++i) {
    for (int j = 0; j < slices; ++j)
      m.add(c[size_t(j)] * radius, s[size_t(j)] * radius, z, c[size_t(j)], s[size_t(j)], 0);
    z += zStep;
  }
  z -= zStep;
  for (int j = 0; j < slices; ++j) m.add(c[size_t(j)] * radius, s[size_t(j)] * radius, z, 0, 0, 1);
  m.add(0, 0, height, 0, 0, 1);
  const uint32_t last = uint32_t(m.v.size() / 3 - 1);
  std::vector<uint32_t> idx;
  if (wire) {
    for (int i = 0; i < slices; ++i)
      idx.insert(idx.end(), {uint32_t(1 + i + slices), uint32_t(1 + i + (stacks + 1) * slices)});
    m.emit(GL_LINES, idx, 0, idx.size());
    for (int i = 0; i < stacks + 1; ++i) {
      idx.clear();
      for (int j = 0; j < slices; ++j) idx.push_back(uint32_t(1 + (i + 1) * slices + j));
      m.emit(GL_LINE_LOOP, idx, 0, idx.size());
    }
    return;
  }
  for (int j = 0; j < slices; ++j) idx.insert(idx.end(), {0u, uint32_t(j + 1)});
  idx.insert(idx.end(), {0u, 1u});
  for (int i = 0; i < stacks; ++i) {
    const uint32_t off = uint32_t(1 + (i + 1) * slices);
    for (int j = 0; j < slices; ++j) idx.insert(idx.end(), {off + uint32_t(j), off + uint32_t(j + slices)});
    idx.insert(idx.end(), {off, off + uint32_t(slices)});
  }
  const uint32_t off = uint32_t(1 + (stacks + 2) * slices);
  for (int j = 0; j < slices; ++j) idx.insert(idx.end(), {off + uint32_t(j), last});
  idx.insert(idx.end(), {off, last});
  const size_t per = size_t(slices + 1) * 2;
  for (int i = 0; i < stacks + 2; ++i) m.emit(GL_TRIANGLE_STRIP, idx, size_t(i) * per, per);
}

void torus(float inner, float outer, int sides, int rings, bool wire) {
  if (sides < 2 || rings < 2 || !sane(sides, rings)) return;
  std::vector<float> spsi, cpsi, sphi, cphi;
  circleTable(spsi, cpsi, rings, false);
  circleTable(sphi, cphi, -sides, false);
  Mesh m;
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < sides; ++i) {
      const float cp = cpsi[size_t(j)], sp = spsi[size_t(j)], ch = cphi[size_t(i)], sh = sphi[size_t(i)];
      m.add(cp * (outer + ch * inner), sp * (outer + ch * inner), sh * inner, cp * ch, sp * ch, sh);
    }
  std::vector<uint32_t> idx;
  if (wire) {
    for (int j = 0; j < rings; ++j) {
      idx.clear();
      for (int i = 0; i < sides; ++i) idx.push_back(uint32_t(j * sides + i));
      m.emit(GL_LINE_LOOP, idx, 0, idx.size());
    }
    for (int i = 0; i < sides; ++i) {
      idx.clear();
      for (int j = 0; j < rings; ++j) idx.push_back(uint32_t(j * sides + i));
      m.emit(GL_LINE_LOOP, idx, 0, idx.size());
    }
    return;
  }
  for (int i = 0; i < sides; ++i) {
    const int ioff = i == sides - 1 ? -i : 1;
    for (int j = 0; j < rings; ++j) {
      const int off = j * sides + i;
      idx.insert(idx.end(), {uint32_t(off), uint32_t(off + ioff)});
    }
    idx.insert(idx.end(), {uint32_t(i), uint32_t(i + ioff)});
  }
  const size_t per = size_t(rings + 1) * 2;
  for (int i = 0; i < sides; ++i) m.emit(GL_TRIANGLE_STRIP, idx, size_t(i) * per, per);
}

// A polyhedron: vertices, faces (each `edges` vertex indices, counter-clockwise from outside)
// and one normal per face.
struct Polyhedron {
  int faces, edges;
  const float* v;
  const uint8_t* vi;
  const float* n;
};

void polyhedron(const Polyhedron& p, float scale, bool wire) {
  static const uint8_t quad[6] = {0, 1, 2, 0, 2, 3};
  static const uint8_t pentagon[9] = {0, 1, 2, 0, 2, 4, 4, 2, 3};
  if (!wire) glBegin(GL_TRIANGLES);
  for (int f = 0; f < p.faces; ++f) {
    const uint8_t* face = p.vi + f * p.edges;
    const float* n = p.n + f * 3;
    auto vertex = [&](int k) {
      const float* v = p.v + face[k] * 3;
      glNormal3fv(n);
      glVertex3f(v[0] * scale, v[1] * scale, v[2] * scale);
    };
    if (wire) {
      glBegin(GL_LINE_LOOP);
      for (int k = 0; k < p.edges; ++k) vertex(k);
      glEnd();
    } else if (p.edges == 3) {
      for (int k = 0; k < 3; ++k) vertex(k);
    } else {
      const uint8_t* split = p.edges == 4 ? quad : pentagon;
      for (int k = 0; k < (p.edges == 4 ? 6 : 9); ++k) vertex(split[k]);
    }
  }
  if (!wire) glEnd();
}

// The solids' vertices, faces and normals: the same figures, numbering and winding as
// freeglut 3 (so its triangles come out in the same order).
constexpr float kCubeV[] = {.5f, .5f, .5f, -.5f, .5f, .5f, -.5f, -.5f, .5f, .5f, -.5f, .5f,
                            .5f, -.5f, -.5f, .5f, .5f, -.5f, -.5f, .5f, -.5f, -.5f, -.5f, -.5f};
constexpr float kCubeN[] = {0, 0, 1, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0, 0, -1};
constexpr uint8_t kCubeVi[] = {0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5};

constexpr float kPhi = 1.61803398875f, kInvPhi = 0.61803398875f;
constexpr float kDodecaV[] = {
    0, kPhi, kInvPhi, -1, 1, 1, -kInvPhi, 0, kPhi, kInvPhi, 0, kPhi, 1, 1, 1,
    0, kPhi, -kInvPhi, 1, 1, -1, kInvPhi, 0, -kPhi, -kInvPhi, 0, -kPhi, -1, 1, -1,
    0, -kPhi, kInvPhi, 1, -1, 1, -1, -1, 1, 0, -kPhi, -kInvPhi, -1, -1, -1,
    1, -1, -1, kPhi, -kInvPhi, 0, kPhi, kInvPhi, 0, -kPhi, kInvPhi, 0, -kPhi, -kInvPhi, 0};
constexpr float kA = 0.525731112119f, kB = 0.850650808354f;
constexpr float kDodecaN[] = {0, kA, kB, 0, kA, -kB, 0, -kA, kB, 0, -kA, -kB, kB, 0, kA, -kB, 0, kA,
                              kB, 0, -kA, -kB, 0, -kA, kA, kB, 0, kA, -kB, 0, -kA, kB, 0, -kA, -kB, 0};
constexpr uint8_t kDodecaVi[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15,
                                 3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9,
                                 17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12};

constexpr float kIcosaV[] = {
    1, 0, 0, 0.447213595500f, 0.894427191000f, 0, 0.447213595500f, 0.276393202252f, 0.850650808354f,
    0.447213595500f, -0.723606797748f, 0.525731112119f, 0.447213595500f, -0.723606797748f, -0.525731112119f,
    0.447213595500f, 0.276393202252f, -0.850650808354f, -0.447213595500f, -0.894427191000f, 0,
    -0.447213595500f, -0.276393202252f, 0.850650808354f, -0.447213595500f, 0.723606797748f, 0.525731112119f,
    -0.447213595500f, 0.723606797748f, -0.525731112119f, -0.447213595500f, -0.276393202252f, -0.850650808354f,
    -1, 0, 0};
constexpr uint8_t kIcosaVi[] = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4,
                                4, 10, 5, 5, 9, 1, 1, 9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9,
                                11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7, 11, 10, 6};
// Face normals as freeglut tabulates them: the normalised cross product of each face's edges.
constexpr float kIcosaN[] = {
    0.760845213037948f, 0.470228201835026f, 0.341640786498800f, 0.760845213036861f, -0.179611190632978f, 0.552786404500000f,
    0.760845213033849f, -0.581234022404097f, 0, 0.760845213036861f, -0.179611190632978f, -0.552786404500000f,
    0.760845213037948f, 0.470228201835026f, -0.341640786498800f, 0.179611190628666f, 0.760845213037948f, 0.552786404498399f,
    0.179611190634277f, -0.290617011204044f, 0.894427191000000f, 0.179611190633958f, -0.940456403667806f, 0,
    0.179611190634278f, -0.290617011204044f, -0.894427191000000f, 0.179611190628666f, 0.760845213037948f, -0.552786404498399f,
    -0.179611190633958f, 0.940456403667806f, 0, -0.179611190634277f, 0.290617011204044f, 0.894427191000000f,
    -0.179611190628666f, -0.760845213037948f, 0.552786404498399f, -0.179611190628666f, -0.760845213037948f, -0.552786404498399f,
    -0.179611190634277f, 0.290617011204044f, -0.894427191000000f, -0.760845213036861f, 0.179611190632978f, -0.552786404500000f,
    -0.760845213033849f, 0.581234022404097f, 0, -0.760845213036861f, 0.179611190632978f, 0.552786404500000f,
    -0.760845213037948f, -0.470228201835026f, 0.341640786498800f, -0.760845213037948f, -0.470228201835026f, -0.341640786498800f};

constexpr float kOctaV[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1};
constexpr float kR3 = 0.577350269189f;  // sqrt(1/3)
constexpr float kOctaN[] = {kR3, kR3, kR3, kR3, kR3, -kR3, kR3, -kR3, kR3, kR3, -kR3, -kR3,
                            -kR3, kR3, kR3, -kR3, kR3, -kR3, -kR3, -kR3, kR3, -kR3, -kR3, -kR3};
constexpr uint8_t kOctaVi[] = {0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4};

// Unit circumradius; each face's normal is minus the vertex not on it.
constexpr float kTetraV[] = {1, 0, 0, -0.333333333333f, 0.942809041582f, 0,
                             -0.333333333333f, -0.471404520791f, 0.816496580928f,
                             -0.333333333333f, -0.471404520791f, -0.816496580928f};
constexpr float kTetraN[] = {-1, 0, 0, 0.333333333333f, -0.942809041582f, 0,
                             0.333333333333f, 0.471404520791f, -0.816496580928f,
                             0.333333333333f, 0.471404520791f, 0.816496580928f};
constexpr uint8_t kTetraVi[] = {1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2};

constexpr float kS2 = 0.707106781187f, kQ = 0.353553390594f;
constexpr float kRhombicV[] = {0, 0, 1, kS2, 0, 0.5f, 0, kS2, 0.5f, -kS2, 0, 0.5f, 0, -kS2, 0.5f,
                               kS2, kS2, 0, -kS2, kS2, 0, -kS2, -kS2, 0, kS2, -kS2, 0,
                               kS2, 0, -0.5f, 0, kS2, -0.5f, -kS2, 0, -0.5f, 0, -kS2, -0.5f, 0, 0, -1};
constexpr float kRhombicN[] = {kQ, kQ, 0.5f, -kQ, kQ, 0.5f, -kQ, -kQ, 0.5f, kQ, -kQ, 0.5f, 0, 1, 0, -1, 0, 0,
                               0, -1, 0, 1, 0, 0, kQ, kQ, -0.5f, -kQ, kQ, -0.5f, -kQ, -kQ, -0.5f, kQ, -kQ, -0.5f};
constexpr uint8_t kRhombicVi[] = {0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3,
                                  7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9};

constexpr Polyhedron kCube{6, 4, kCubeV, kCubeVi, kCubeN};
constexpr Polyhedron kRhombicDodecahedron{12, 4, kRhombicV, kRhombicVi, kRhombicN};
constexpr Polyhedron kDodecahedron{12, 5, kDodecaV, kDodecaVi, kDodecaN};
constexpr Polyhedron kIcosahedron{20, 3, kIcosaV, kIcosaVi, kIcosaN};
constexpr Polyhedron kOctahedron{8, 3, kOctaV, kOctaVi, kOctaN};
constexpr Polyhedron kTetrahedron{4, 3, kTetraV, kTetraVi, kTetraN};

void sponge(int levels, const double offset[3], float scale, bool wire) {
  if (levels < 0 || levels > 8) return;  // 4^8 tetrahedra is already 65536
  if (levels == 0) {
    if (!wire) glBegin(GL_TRIANGLES);
    for (int f = 0; f < 4; ++f) {
      if (wire) glBegin(GL_LINE_LOOP);
      for (int k = 0; k < 3; ++k) {
        const float* v = kTetraV + kTetraVi[f * 3 + k] * 3;
        glNormal3fv(kTetraN + f * 3);
        glVertex3f(float(offset[0]) + scale * v[0], float(offset[1]) + scale * v[1], float(offset[2]) + scale * v[2]);
      }
      if (wire) glEnd();
    }
    if (!wire) glEnd();
    return;
  }
  scale /= 2.0f;
  for (int i = 0; i < 4; ++i) {
    const double local[3] = {offset[0] + scale * kTetraV[i * 3], offset[1] + scale * kTetraV[i * 3 + 1],
                             offset[2] + scale * kTetraV[i * 3 + 2]};
    sponge(levels - 1, local, scale, wire);
  }
}

}  // namespace
}  // namespace gl_compat::glut

using namespace gl_compat::glut;

extern "C" {

FGAPI void FGAPIENTRY glutSolidSphere(double r, GLint slices, GLint stacks) { sphere(float(r), slices, stacks, false); }
FGAPI void FGAPIENTRY glutWireSphere(double r, GLint slices, GLint stacks) { sphere(float(r), slices, stacks, true); }
FGAPI void FGAPIENTRY glutSolidCone(double b, double h, GLint slices, GLint stacks) { cone(float(b), float(h), slices, stacks, false); }
FGAPI void FGAPIENTRY glutWireCone(double b, double h, GLint slices, GLint stacks) { cone(float(b), float(h), slices, stacks, true); }
FGAPI void FGAPIENTRY glutSolidCylinder(double r, double h, GLint slices, GLint stacks) { cylinder(float(r), float(h), slices, stacks, false); }
FGAPI void FGAPIENTRY glutWireCylinder(double r, double h, GLint slices, GLint stacks) { cylinder(float(r), float(h), slices, stacks, true); }
FGAPI void FGAPIENTRY glutSolidTorus(double in, double out, GLint sides, GLint rings) { torus(float(in), float(out), sides, rings, false); }
FGAPI void FGAPIENTRY glutWireTorus(double in, double out, GLint sides, GLint rings) { torus(float(in), float(out), sides, rings, true); }
FGAPI void FGAPIENTRY glutSolidCube(double size) { polyhedron(kCube, float(size), false); }
FGAPI void FGAPIENTRY glutWireCube(double size) { polyhedron(kCube, float(size), true); }
FGAPI void FGAPIENTRY glutSolidDodecahedron(void) { polyhedron(kDodecahedron, 1.0f, false); }
FGAPI void FGAPIENTRY glutWireDodecahedron(void) { polyhedron(kDodecahedron, 1.0f, true); }
FGAPI void FGAPIENTRY glutSolidIcosahedron(void) { polyhedron(kIcosahedron, 1.0f, false); }
FGAPI void FGAPIENTRY glutWireIcosahedron(void) { polyhedron(kIcosahedron, 1.0f, true); }
FGAPI void FGAPIENTRY glutSolidOctahedron(void) { polyhedron(kOctahedron, 1.0f, false); }
FGAPI void FGAPIENTRY glutWireOctahedron(void) { polyhedron(kOctahedron, 1.0f, true); }
FGAPI void FGAPIENTRY glutSolidTetrahedron(void) { polyhedron(kTetrahedron, 1.0f, false); }
FGAPI void FGAPIENTRY glutWireTetrahedron(void) { polyhedron(kTetrahedron, 1.0f, true); }
FGAPI void FGAPIENTRY glutSolidSierpinskiSponge(int levels, double offset[3], double scale) {
  if (offset) sponge(levels, offset, float(scale), false);
}
FGAPI void FGAPIENTRY glutWireSierpinskiSponge(int levels, double offset[3], double scale) {
  if (offset) sponge(levels, offset, float(scale), true);
}
FGAPI void FGAPIENTRY glutSolidRhombicDodecahedron(void) { polyhedron(kRhombicDodecahedron, 1.0f, false); }
FGAPI void FGAPIENTRY glutWireRhombicDodecahedron(void) { polyhedron(kRhombicDodecahedron, 1.0f, true); }

}  // extern "C"

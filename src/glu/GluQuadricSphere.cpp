// src/glu/GluQuadricSphere.cpp — gluSphere (GLU 1.3 §6.3): centred on the origin, slices around
// z and stacks from the north pole (+z) to the south pole, in SGI's order (GluQuadric.h).
// Untextured fills close the poles with triangle fans; textured fills use quad strips all the
// way, since the pole's texture coordinate differs per slice. s = 1 - i/slices, t = 1 - j/stacks.
#include "glu/GluQuadric.h"

using namespace gl_compat::glu;

namespace {

// Tables around (a: by slice i) and down (b: by stack j). 1 = vertex positions (b scaled by the
// radius, with exact zeros at the poles so the sphere closes), 2 = per-vertex normals, 3 = face
// normals half a step earlier (flat shading takes the last vertex of each face).
struct SphereTables {
  Ring sin1a{}, cos1a{}, sin2a{}, cos2a{}, sin3a{}, cos3a{};
  Ring sin1b{}, cos1b{}, sin2b{}, cos2b{}, sin3b{}, cos3b{};
};

void fillSphereTables(const GLUquadric& q, double radius, int slices, int stacks, bool want2, bool want3,
                      SphereTables& t) {
  const float sign = q.orientation == GLU_OUTSIDE ? 1.0f : -1.0f;
  for (int i = 0; i < slices; ++i) {
    const float angle = float(2 * kPi * i / slices);
    t.sin1a[i] = sinOf(angle);
    t.cos1a[i] = cosOf(angle);
    if (want2) {
      t.sin2a[i] = t.sin1a[i];
      t.cos2a[i] = t.cos1a[i];
    }
  }
  for (int j = 0; j <= stacks; ++j) {
    const float angle = float(kPi * j / stacks);
    if (want2) {
      t.sin2b[j] = sign * sinOf(angle);
      t.cos2b[j] = sign * cosOf(angle);
    }
    t.sin1b[j] = float(radius * std::sin(double(angle)));
    t.cos1b[j] = float(radius * std::cos(double(angle)));
  }
  t.sin1b[0] = 0;
  t.sin1b[stacks] = 0;
  if (want3) {
    for (int i = 0; i < slices; ++i) {
      const float angle = float(2 * kPi * (i - 0.5) / slices);
      t.sin3a[i] = sinOf(angle);
      t.cos3a[i] = cosOf(angle);
    }
    for (int j = 0; j <= stacks; ++j) {
      const float angle = float(kPi * (j - 0.5) / stacks);
      t.sin3b[j] = sign * sinOf(angle);
      t.cos3b[j] = sign * cosOf(angle);
    }
  }
  t.sin1a[slices] = t.sin1a[0];
  t.cos1a[slices] = t.cos1a[0];
  t.sin2a[slices] = t.sin2a[0];
  t.cos2a[slices] = t.cos2a[0];
  t.sin3a[slices] = t.sin3a[0];
  t.cos3a[slices] = t.cos3a[0];
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY gluSphere(GLUquadric* quad, GLdouble radius, GLint slices, GLint stacks) {
  if (!quad) return;
  if (slices >= kQuadricCache) slices = kQuadricCache - 1;
  if (stacks >= kQuadricCache) stacks = kQuadricCache - 1;
  if (slices < 2 || stacks < 1 || radius < 0.0) return quadricError(quad, GLU_INVALID_VALUE);

  const GLUquadric& q = *quad;
  const QuadricEmit e{q};
  const bool want2 = e.smooth() || (e.flat() && q.drawStyle == GLU_LINE);
  const bool want3 = e.flat() && q.drawStyle != GLU_POINT;
  SphereTables t;
  fillSphereTables(q, radius, slices, stacks, want2, want3, t);

  // Normal from a slice table (x, y scaled by a stack's sine) and a stack's cosine.
  auto normalAt = [&](const Ring& sa, const Ring& ca, int i, float s, float c) { e.normal(sa[i] * s, ca[i] * s, c); };
  auto ringVertex = [&](int i, float sinStack, float z) {
    e.vertex(sinStack * t.sin1a[i], sinStack * t.cos1a[i], z);
  };
  auto texAt = [&](int i, int j) { e.tex(1 - float(i) / slices, 1 - float(j) / stacks); };

  switch (q.drawStyle) {
    case GLU_FILL: {
      int first = 0, last = stacks;
      if (!q.texture) {
        first = 1;
        last = stacks - 1;
        // North cap: a fan from the pole over stack 1. Flat normals skip the fan's first rim
        // vertex when it would be the last of no face.
        {
          const float rimSin = t.sin1b[1], rimZ = t.cos1b[1];
          float ns = 0, nc = 0;
          if (e.flat()) {
            ns = t.sin3b[1];
            nc = t.cos3b[1];
          } else if (e.smooth()) {
            ns = t.sin2b[1];
            nc = t.cos2b[1];
            normalAt(t.sin2a, t.cos2a, 0, t.sin2b[0], t.cos2b[0]);
          }
          glBegin(GL_TRIANGLE_FAN);
          e.vertex(0.0f, 0.0f, float(radius));
          auto rim = [&](int i, bool skipFlat) {
            if (e.smooth()) normalAt(t.sin2a, t.cos2a, i, ns, nc);
            else if (e.flat() && !skipFlat) normalAt(t.sin3a, t.cos3a, e.outside() ? i + 1 : i, ns, nc);
            ringVertex(i, rimSin, rimZ);
          };
          if (e.outside())
            for (int i = slices; i >= 0; --i) rim(i, i == slices);
          else
            for (int i = 0; i <= slices; ++i) rim(i, false);
          glEnd();
        }
        // South cap: a fan from the pole over stack stacks-1. SGI's smooth pole normal indexes
        // the slice table by `stacks` (kept: it decides the pole vertex's normal).
        {
          const float rimSin = t.sin1b[stacks - 1], rimZ = t.cos1b[stacks - 1];
          float ns = 0, nc = 0;
          if (e.flat()) {
            ns = t.sin3b[stacks];
            nc = t.cos3b[stacks];
          } else if (e.smooth()) {
            ns = t.sin2b[stacks - 1];
            nc = t.cos2b[stacks - 1];
            normalAt(t.sin2a, t.cos2a, stacks, t.sin2b[stacks], t.cos2b[stacks]);
          }
          glBegin(GL_TRIANGLE_FAN);
          e.vertex(0.0f, 0.0f, float(-radius));
          auto rim = [&](int i, bool skipFlat) {
            if (e.smooth()) normalAt(t.sin2a, t.cos2a, i, ns, nc);
            else if (e.flat() && !skipFlat) normalAt(t.sin3a, t.cos3a, e.outside() ? i : i + 1, ns, nc);
            ringVertex(i, rimSin, rimZ);
          };
          if (e.outside())
            for (int i = 0; i <= slices; ++i) rim(i, false);
          else
            for (int i = slices; i >= 0; --i) rim(i, i == slices);
          glEnd();
        }
      }
      for (int j = first; j < last; ++j) {
        const float zLow = t.cos1b[j], zHigh = t.cos1b[j + 1];
        const float sinLow = t.sin1b[j], sinHigh = t.sin1b[j + 1];
        // Normals of the first and second vertex of each pair along the strip.
        float s3 = 0, c3 = 0, s4 = 0, c4 = 0;
        if (e.flat()) {
          s4 = t.sin3b[j + 1];
          c4 = t.cos3b[j + 1];
        } else if (e.smooth()) {
          const int a = e.outside() ? j + 1 : j, b = e.outside() ? j : j + 1;
          s3 = t.sin2b[a];
          c3 = t.cos2b[a];
          s4 = t.sin2b[b];
          c4 = t.cos2b[b];
        }
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (e.smooth()) normalAt(t.sin2a, t.cos2a, i, s3, c3);
          if (e.outside()) {
            texAt(i, j + 1);
            ringVertex(i, sinHigh, zHigh);
          } else {
            texAt(i, j);
            ringVertex(i, sinLow, zLow);
          }
          if (e.smooth()) normalAt(t.sin2a, t.cos2a, i, s4, c4);
          else if (e.flat()) normalAt(t.sin3a, t.cos3a, i, s4, c4);
          if (e.outside()) {
            texAt(i, j);
            ringVertex(i, sinLow, zLow);
          } else {
            texAt(i, j + 1);
            ringVertex(i, sinHigh, zHigh);
          }
        }
        glEnd();
      }
      break;
    }
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i < slices; ++i) {
          if (q.normals != GLU_NONE) normalAt(t.sin2a, t.cos2a, i, t.sin2b[j], t.cos2b[j]);
          texAt(i, j);
          ringVertex(i, t.sin1b[j], t.cos1b[j]);
        }
      glEnd();
      break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
      // Circles of latitude (not the poles), then meridians pole to pole.
      for (int j = 1; j < stacks; ++j) {
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (e.flat()) normalAt(t.sin3a, t.cos3a, i, t.sin2b[j], t.cos2b[j]);
          else if (e.smooth()) normalAt(t.sin2a, t.cos2a, i, t.sin2b[j], t.cos2b[j]);
          texAt(i, j);
          ringVertex(i, t.sin1b[j], t.cos1b[j]);
        }
        glEnd();
      }
      for (int i = 0; i < slices; ++i) {
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= stacks; ++j) {
          if (e.flat()) e.normal(t.sin2a[i] * t.sin3b[j], t.cos2a[i] * t.sin3b[j], t.cos3b[j]);
          else if (e.smooth()) e.normal(t.sin2a[i] * t.sin2b[j], t.cos2a[i] * t.sin2b[j], t.cos2b[j]);
          texAt(i, j);
          e.vertex(t.sin1a[i] * t.sin1b[j], t.cos1a[i] * t.sin1b[j], t.cos1b[j]);
        }
        glEnd();
      }
      break;
    default:
      break;
  }
}

}  // extern "C"

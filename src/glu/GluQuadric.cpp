// src/glu/GluQuadric.cpp — the quadric object (GLU 1.3 §6.1–6.2): gluNewQuadric,
// gluDeleteQuadric, gluQuadricCallback (GLU_ERROR), gluQuadricDrawStyle/Normals/Orientation/
// Texture, and gluCylinder (§6.4). The shapes' emission order and arithmetic follow SGI's GLU
// (GluQuadric.h); the sphere and the disks live in GluQuadricSphere.cpp and GluQuadricDisk.cpp.
#include "glu/GluQuadric.h"

#include <new>

using namespace gl_compat::glu;

namespace {

// gluCylinder's rings: vertex directions, per-vertex normals (smooth, and flat lines), and per-face
// normals (flat) half a slice earlier, so that the last vertex of each quad — GL's flat-shading
// vertex — carries the normal of that face.
struct CylinderTables {
  Ring sinV{}, cosV{}, sinN{}, cosN{}, sinF{}, cosF{};
};

void fillCylinderTables(const GLUquadric& q, int slices, float xyRatio, bool wantVertexNormals, bool wantFaceNormals,
                        CylinderTables& t) {
  const float sign = q.orientation == GLU_OUTSIDE ? 1.0f : -1.0f;
  for (int i = 0; i < slices; ++i) {
    const float angle = float(2 * kPi * i / slices);
    if (wantVertexNormals) {
      t.sinN[i] = float(sign * xyRatio * std::sin(double(angle)));
      t.cosN[i] = float(sign * xyRatio * std::cos(double(angle)));
    }
    t.sinV[i] = sinOf(angle);
    t.cosV[i] = cosOf(angle);
  }
  if (wantFaceNormals)
    for (int i = 0; i < slices; ++i) {
      const float angle = float(2 * kPi * (i - 0.5) / slices);
      t.sinF[i] = float(sign * xyRatio * std::sin(double(angle)));
      t.cosF[i] = float(sign * xyRatio * std::cos(double(angle)));
    }
  t.sinV[slices] = t.sinV[0];
  t.cosV[slices] = t.cosV[0];
  t.sinN[slices] = t.sinN[0];
  t.cosN[slices] = t.cosN[0];
  t.sinF[slices] = t.sinF[0];
  t.cosF[slices] = t.cosF[0];
}

}  // namespace

extern "C" {

GLAPI GLUquadric* GLAPIENTRY gluNewQuadric(void) { return new (std::nothrow) GLUquadric{}; }

GLAPI void GLAPIENTRY gluDeleteQuadric(GLUquadric* quad) { delete quad; }

GLAPI void GLAPIENTRY gluQuadricCallback(GLUquadric* quad, GLenum which, _GLUfuncptr fn) {
  if (!quad) return;
  if (which != GLU_ERROR) return quadricError(quad, GLU_INVALID_ENUM);
  quad->errorCallback = reinterpret_cast<void(GLAPIENTRYP)(GLenum)>(fn);
}

GLAPI void GLAPIENTRY gluQuadricDrawStyle(GLUquadric* quad, GLenum draw) {
  if (!quad) return;
  if (draw != GLU_FILL && draw != GLU_LINE && draw != GLU_SILHOUETTE && draw != GLU_POINT)
    return quadricError(quad, GLU_INVALID_ENUM);
  quad->drawStyle = draw;
}

GLAPI void GLAPIENTRY gluQuadricNormals(GLUquadric* quad, GLenum normal) {
  if (!quad) return;
  if (normal != GLU_SMOOTH && normal != GLU_FLAT && normal != GLU_NONE) return quadricError(quad, GLU_INVALID_ENUM);
  quad->normals = normal;
}

GLAPI void GLAPIENTRY gluQuadricOrientation(GLUquadric* quad, GLenum orientation) {
  if (!quad) return;
  if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) return quadricError(quad, GLU_INVALID_ENUM);
  quad->orientation = orientation;
}

GLAPI void GLAPIENTRY gluQuadricTexture(GLUquadric* quad, GLboolean texture) {
  if (quad) quad->texture = texture != GL_FALSE;
}

// A cylinder along +z from base (z = 0) to top (z = height), slices around and stacks along.
// Texture s runs 1 → 0 around (s = 1 - i/slices), t = j/stacks along.
GLAPI void GLAPIENTRY gluCylinder(GLUquadric* quad, GLdouble base, GLdouble top, GLdouble height, GLint slices,
                                  GLint stacks) {
  if (!quad) return;
  if (slices >= kQuadricCache) slices = kQuadricCache - 1;
  if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0) return quadricError(quad, GLU_INVALID_VALUE);
  const float deltaRadius = float(base - top);
  const float length = float(std::sqrt(deltaRadius * deltaRadius + height * height));
  if (length == 0.0f) return quadricError(quad, GLU_INVALID_VALUE);

  const GLUquadric& q = *quad;
  const QuadricEmit e{q};
  const bool lines = q.drawStyle == GLU_LINE;
  const bool wantVertexNormals = e.smooth() || (e.flat() && lines);
  const bool wantFaceNormals = e.flat() && q.drawStyle != GLU_POINT;
  // The z component keeps its sign inside (measured): only x and y flip with the orientation.
  const float zNormal = deltaRadius / length;
  const float xyRatio = float(height / length);
  CylinderTables t;
  fillCylinderTables(q, slices, xyRatio, wantVertexNormals, wantFaceNormals, t);

  auto zAt = [&](int j) { return float(j * height / stacks); };
  auto radiusAt = [&](int j) { return float(base - deltaRadius * (float(j) / stacks)); };
  auto sAt = [&](int i) { return 1 - float(i) / slices; };
  auto tAt = [&](int j) { return float(j) / stacks; };
  // One ring vertex: texture coordinate then position.
  auto ringVertex = [&](int i, int j, float r, float z) {
    e.tex(sAt(i), tAt(j));
    e.vertex(r * t.sinV[i], r * t.cosV[i], z);
  };
  // Smooth normal, or the face normal when flat (per vertex of a strip around).
  auto stripNormal = [&](int i) {
    if (e.flat()) e.normal(t.sinF[i], t.cosF[i], zNormal);
    else if (e.smooth()) e.normal(t.sinN[i], t.cosN[i], zNormal);
  };
  // The lines along the height, one per slice: one normal per line, whose z is 0 (measured:
  // SGI's leaves out the cone's slope here, unlike everywhere else).
  auto lengthwiseLines = [&] {
    for (int i = 0; i < slices; ++i) {
      if (q.normals != GLU_NONE) e.normal(t.sinN[i], t.cosN[i], 0.0f);
      glBegin(GL_LINE_STRIP);
      for (int j = 0; j <= stacks; ++j) ringVertex(i, j, radiusAt(j), zAt(j));
      glEnd();
    }
  };

  switch (q.drawStyle) {
    case GLU_FILL:
      // One quad strip per stack, even for a cone's apex (SGI keeps the strip there).
      for (int j = 0; j < stacks; ++j) {
        const float zLow = zAt(j), zHigh = zAt(j + 1);
        const float rLow = radiusAt(j), rHigh = radiusAt(j + 1);
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          stripNormal(i);
          if (e.outside()) {
            ringVertex(i, j, rLow, zLow);
            ringVertex(i, j + 1, rHigh, zHigh);
          } else {
            ringVertex(i, j + 1, rHigh, zHigh);
            ringVertex(i, j, rLow, zLow);
          }
        }
        glEnd();
      }
      break;
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < slices; ++i) {
        if (q.normals != GLU_NONE) e.normal(t.sinN[i], t.cosN[i], zNormal);
        for (int j = 0; j <= stacks; ++j) ringVertex(i, j, radiusAt(j), zAt(j));
      }
      glEnd();
      break;
    case GLU_LINE:
    case GLU_SILHOUETTE: {
      // Rings around: the interior ones for GLU_LINE only, then both ends; then the lines along.
      auto ringLine = [&](int j) {
        const float z = zAt(j), r = radiusAt(j);
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          stripNormal(i);
          ringVertex(i, j, r, z);
        }
        glEnd();
      };
      if (lines)
        for (int j = 1; j < stacks; ++j) ringLine(j);
      ringLine(0);
      ringLine(stacks);
      lengthwiseLines();
      break;
    }
    default:
      break;
  }
}

}  // extern "C"

// src/glu/GluQuadricDisk.cpp — gluDisk and gluPartialDisk (GLU 1.3 §6.5–6.6): a flat ring in
// z = 0, slices around and loops from the outer radius inwards, in SGI's order (GluQuadric.h).
// Texture coordinates map the outer circle onto the unit square: (r/outer/2)·(sin, cos) + 0.5.
#include "glu/GluQuadric.h"

using namespace gl_compat::glu;

extern "C" {

// Angles are degrees clockwise from +y (x = r·sin, y = r·cos). A sweep beyond ±360 draws the
// whole disk; a negative sweep is drawn from start + sweep forwards.
GLAPI void GLAPIENTRY gluPartialDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops,
                                     GLdouble start, GLdouble sweep) {
  if (!quad) return;
  if (slices >= kQuadricCache) slices = kQuadricCache - 1;
  if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer)
    return quadricError(quad, GLU_INVALID_VALUE);
  if (sweep < -360.0 || sweep > 360.0) sweep = 360.0;
  if (sweep < 0) {
    start += sweep;
    sweep = -sweep;
  }
  const bool whole = sweep == 360.0;
  // A partial disk has one more radial line than it has slices.
  const int radials = whole ? slices : slices + 1;
  const float deltaRadius = float(outer - inner);

  const GLUquadric& q = *quad;
  const QuadricEmit e{q};
  Ring sinV{}, cosV{};
  const float offset = float(start / 180.0 * kPi);
  for (int i = 0; i <= slices; ++i) {
    const float angle = float(offset + ((kPi * sweep) / 180.0) * i / slices);
    sinV[i] = sinOf(angle);
    cosV[i] = cosOf(angle);
  }
  if (whole) {
    sinV[slices] = sinV[0];
    cosV[slices] = cosV[0];
  }
  // One normal for the whole disk, before any primitive.
  if (q.normals != GLU_NONE) e.normal(0.0f, 0.0f, e.outside() ? 1.0f : -1.0f);

  auto radiusAt = [&](int j) { return float(outer - deltaRadius * (float(j) / loops)); };
  auto texScale = [&](float r) { return float(r / outer / 2); };
  auto ringVertex = [&](int i, float r, float texR) {
    if (q.texture) e.tex(float(texR * sinV[i] + 0.5), float(texR * cosV[i] + 0.5));
    e.vertex(r * sinV[i], r * cosV[i], 0.0f);
  };
  // A circle at loop j, as one line strip around.
  auto circle = [&](int j) {
    const float r = radiusAt(j), texR = q.texture ? texScale(r) : 0.0f;
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) ringVertex(i, r, texR);
    glEnd();
  };
  // A radial line at slice i, from the outer circle inwards.
  auto radial = [&](int i) {
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= loops; ++j) {
      const float r = radiusAt(j);
      ringVertex(i, r, q.texture ? texScale(r) : 0.0f);
    }
    glEnd();
  };

  switch (q.drawStyle) {
    case GLU_FILL: {
      int strips = loops;
      if (inner == 0.0) {
        // The innermost loop is a fan around the centre, wound by the orientation.
        strips = loops - 1;
        glBegin(GL_TRIANGLE_FAN);
        e.tex(0.5f, 0.5f);
        e.vertex(0.0f, 0.0f, 0.0f);
        const float r = float(outer - deltaRadius * (float(loops - 1) / loops));
        const float texR = q.texture ? texScale(r) : 0.0f;
        if (e.outside())
          for (int i = slices; i >= 0; --i) ringVertex(i, r, texR);
        else
          for (int i = 0; i <= slices; ++i) ringVertex(i, r, texR);
        glEnd();
      }
      for (int j = 0; j < strips; ++j) {
        const float rLow = radiusAt(j), rHigh = radiusAt(j + 1);
        const float texLow = q.texture ? texScale(rLow) : 0.0f, texHigh = q.texture ? texScale(rHigh) : 0.0f;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (e.outside()) {
            ringVertex(i, rLow, texLow);
            ringVertex(i, rHigh, texHigh);
          } else {
            ringVertex(i, rHigh, texHigh);
            ringVertex(i, rLow, texLow);
          }
        }
        glEnd();
      }
      break;
    }
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < radials; ++i)
        for (int j = 0; j <= loops; ++j) {
          const float r = radiusAt(j);
          ringVertex(i, r, q.texture ? texScale(r) : 0.0f);
        }
      glEnd();
      break;
    case GLU_LINE:
      if (inner == outer) {
        // A circle of zero width: one strip, textured as the unit circle.
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          e.tex(float(sinV[i] / 2 + 0.5), float(cosV[i] / 2 + 0.5));
          e.vertex(float(inner * sinV[i]), float(inner * cosV[i]), 0.0f);
        }
        glEnd();
        break;
      }
      for (int j = 0; j <= loops; ++j) circle(j);
      for (int i = 0; i < radials; ++i) radial(i);
      break;
    case GLU_SILHOUETTE:
      // The two straight edges of a partial disk, then the outer and inner circles.
      if (sweep < 360.0) {
        radial(0);
        radial(slices);
      }
      circle(0);
      if (inner != outer) circle(loops);
      break;
    default:
      break;
  }
}

GLAPI void GLAPIENTRY gluDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops) {
  gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0);
}

}  // extern "C"

// src/eval/Evaluate.h — evaluating the enabled maps at a domain point and emitting the result
// through the immediate-mode path (GL 1.5 §5.1), and the grid commands built on it.
#pragma once
#include <GL/gl.h>

namespace gl_compat {

class Context;

// glEvalCoord1/2: every enabled map of that dimension, then a vertex if a vertex map is enabled.
void evalCoord1(Context& c, float u);
void evalCoord2(Context& c, float u, float v);
// glEvalPoint1/2: the grid point i (and j), u = i·du + u1 as the reference computes it.
void evalPoint1(Context& c, int i);
void evalPoint2(Context& c, int i, int j);
// glEvalMesh1/2 with a checked mode, outside glBegin/glEnd. The reference steps u (and v) by
// adding du to u1 + i1·du (probed: not i·du + u1 as glEvalPoint), so these do the same.
void evalMesh1(Context& c, GLenum mode, int i1, int i2);
void evalMesh2(Context& c, GLenum mode, int i1, int i2, int j1, int j2);

}  // namespace gl_compat

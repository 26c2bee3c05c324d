// src/state/api_matrix.cpp — matrix modes, stacks and the matrix commands (GL 1.5 §2.11.2).
// Matrices are float, multiplied in float, as the reference keeps them; frustum/ortho/rotate
// are built in double from the double arguments and then rounded.
#include <cmath>

#include "state/Context.h"

using namespace gl_compat;

namespace {

MatrixStack* currentStack(Context& c) {
  switch (c.st.matrixMode) {
    case GL_MODELVIEW: return &c.st.modelview;
    case GL_PROJECTION: return &c.st.projection;
    case GL_TEXTURE: return &c.st.texture[c.st.activeTexture];
    default: return nullptr;
  }
}

// Replace or post-multiply the current matrix (C = C * M).
void apply(const Mat4& m, bool load) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  MatrixStack* s = currentStack(*ctx);
  if (load) s->top() = m;
  else s->top() = s->top() * m;
  ctx->markDirty(kDirtyTransform);
}

Mat4 fromColumnMajor(const double* v) {
  Mat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = float(v[c * 4 + r]);
  return m;
}
Mat4 fromColumnMajor(const float* v) {
  Mat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = v[c * 4 + r];
  return m;
}

// §2.11.2 glRotate: rotation by angle degrees about (x,y,z), normalised — in the reference's
// arithmetic, which decides the matrix's last bits (probed: glRotatef(25, 0.3, 1, 0.2) gave
// 1-ulp differences in 6 entries when this was computed in double): angle·π/180 in double,
// rounded to float, then sinf and cosf; a rotation about one coordinate axis writes c and ±s
// alone (the rest stays the identity's exact 0 and 1); otherwise the axis is normalised in
// float and each entry is (1−c)·ab ± c or ± a·s in float. An axis shorter than 1e-4 leaves
// the matrix unchanged. glRotated rounds its arguments to float first, as the reference does.
Mat4 rotation(float angle, float x, float y, float z) {
  const float rad = float(double(angle) * M_PI / 180.0);
  const float s = sinf(rad), c = cosf(rad);
  float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  auto M = [&m](int row, int col) -> float& { return m[col * 4 + row]; };
  if (x == 0.0f && y == 0.0f && z != 0.0f) {
    M(0, 0) = c, M(1, 1) = c;
    M(0, 1) = z < 0.0f ? s : -s;
    M(1, 0) = z < 0.0f ? -s : s;
  } else if (x == 0.0f && z == 0.0f && y != 0.0f) {
    M(0, 0) = c, M(2, 2) = c;
    M(0, 2) = y < 0.0f ? -s : s;
    M(2, 0) = y < 0.0f ? s : -s;
  } else if (y == 0.0f && z == 0.0f && x != 0.0f) {
    M(1, 1) = c, M(2, 2) = c;
    M(1, 2) = x < 0.0f ? s : -s;
    M(2, 1) = x < 0.0f ? -s : s;
  } else {
    const float mag = std::sqrt(x * x + y * y + z * z);
    if (!(mag > 1.0e-4f)) return Mat4(1.0f);  // also NaN: the matrix is left unchanged
    x /= mag, y /= mag, z /= mag;
    const float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s, oneC = 1.0f - c;
    M(0, 0) = (oneC * xx) + c;
    M(0, 1) = (oneC * xy) - zs;
    M(0, 2) = (oneC * zx) + ys;
    M(1, 0) = (oneC * xy) + zs;
    M(1, 1) = (oneC * yy) + c;
    M(1, 2) = (oneC * yz) - xs;
    M(2, 0) = (oneC * zx) - ys;
    M(2, 1) = (oneC * yz) + xs;
    M(2, 2) = (oneC * zz) + c;
  }
  return fromColumnMajor(m);
}

void frustumOrOrtho(bool frustum, double l, double r, double b, double t, double n, double f) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (l == r || b == t || n == f || (frustum && (n <= 0 || f <= 0)))
    return ctx->recordError(GL_INVALID_VALUE);
  // The §2.11.2 matrices in the reference's arithmetic: the arguments rounded to float, every
  // entry computed in float (probed: in double, 9 entries of 6 uneven boxes were 1 ulp off).
  const float L = float(l), R = float(r), B = float(b), T = float(t), N = float(n), F = float(f);
  float m[16] = {0};
  if (frustum) {
    m[0] = (2.0f * N) / (R - L);
    m[5] = (2.0f * N) / (T - B);
    m[8] = (R + L) / (R - L);
    m[9] = (T + B) / (T - B);
    m[10] = -(F + N) / (F - N);
    m[11] = -1;
    m[14] = -(2.0f * F * N) / (F - N);
  } else {
    m[0] = 2.0f / (R - L);
    m[5] = 2.0f / (T - B);
    m[10] = -2.0f / (F - N);
    m[12] = -(R + L) / (R - L);
    m[13] = -(T + B) / (T - B);
    m[14] = -(F + N) / (F - N);
    m[15] = 1;
  }
  apply(fromColumnMajor(m), false);
}

template <class T>
void multOrLoadTranspose(const T* v, bool load) {
  T t[16];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) t[i * 4 + j] = v[j * 4 + i];
  apply(fromColumnMajor(t), load);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glMatrixMode(GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
    return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.matrixMode = mode;
}

GLAPI void GLAPIENTRY glPushMatrix(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  MatrixStack* s = currentStack(*ctx);
  if (int(s->stack.size()) >= s->maxDepth) return ctx->recordError(GL_STACK_OVERFLOW);
  s->stack.push_back(s->top());
}

GLAPI void GLAPIENTRY glPopMatrix(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  MatrixStack* s = currentStack(*ctx);
  if (s->stack.size() <= 1) return ctx->recordError(GL_STACK_UNDERFLOW);
  s->stack.pop_back();
  ctx->markDirty(kDirtyTransform);
}

GLAPI void GLAPIENTRY glLoadIdentity(void) { apply(Mat4(1.0f), true); }
GLAPI void GLAPIENTRY glLoadMatrixf(const GLfloat* m) { if (m) apply(fromColumnMajor(m), true); }
GLAPI void GLAPIENTRY glLoadMatrixd(const GLdouble* m) { if (m) apply(fromColumnMajor(m), true); }
GLAPI void GLAPIENTRY glMultMatrixf(const GLfloat* m) { if (m) apply(fromColumnMajor(m), false); }
GLAPI void GLAPIENTRY glMultMatrixd(const GLdouble* m) { if (m) apply(fromColumnMajor(m), false); }
GLAPI void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat* m) { if (m) multOrLoadTranspose(m, true); }
GLAPI void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble* m) { if (m) multOrLoadTranspose(m, true); }
GLAPI void GLAPIENTRY glMultTransposeMatrixf(const GLfloat* m) { if (m) multOrLoadTranspose(m, false); }
GLAPI void GLAPIENTRY glMultTransposeMatrixd(const GLdouble* m) { if (m) multOrLoadTranspose(m, false); }

GLAPI void GLAPIENTRY glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { apply(rotation(a, x, y, z), false); }
GLAPI void GLAPIENTRY glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  apply(rotation(float(a), float(x), float(y), float(z)), false);
}

GLAPI void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  Mat4 m(1.0f);
  m[3] = Vec4(float(x), float(y), float(z), 1.0f);
  apply(m, false);
}
GLAPI void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) { glTranslated(x, y, z); }
GLAPI void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  Mat4 m(1.0f);
  m[0][0] = float(x);
  m[1][1] = float(y);
  m[2][2] = float(z);
  apply(m, false);
}
GLAPI void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) { glScaled(x, y, z); }

GLAPI void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  frustumOrOrtho(true, l, r, b, t, n, f);
}
GLAPI void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  frustumOrOrtho(false, l, r, b, t, n, f);
}

}  // extern "C"

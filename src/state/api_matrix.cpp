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

// §2.11.2 glRotate: rotation by angle degrees about (x,y,z), normalised.
Mat4 rotation(double angle, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  if (len == 0.0 || !std::isfinite(len)) return Mat4(1.0f);  // Mesa leaves the matrix unchanged
  x /= len;
  y /= len;
  z /= len;
  const double a = angle * (M_PI / 180.0);
  const double c = std::cos(a), s = std::sin(a), ic = 1.0 - c;
  const double m[16] = {x * x * ic + c,     y * x * ic + z * s, x * z * ic - y * s, 0,
                        x * y * ic - z * s, y * y * ic + c,     y * z * ic + x * s, 0,
                        x * z * ic + y * s, y * z * ic - x * s, z * z * ic + c,     0,
                        0,                  0,                  0,                  1};
  return fromColumnMajor(m);
}

void frustumOrOrtho(bool frustum, double l, double r, double b, double t, double n, double f) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (l == r || b == t || n == f || (frustum && (n <= 0 || f <= 0)))
    return ctx->recordError(GL_INVALID_VALUE);
  double m[16] = {0};
  if (frustum) {  // §2.11.2 equation for glFrustum
    m[0] = 2 * n / (r - l);
    m[5] = 2 * n / (t - b);
    m[8] = (r + l) / (r - l);
    m[9] = (t + b) / (t - b);
    m[10] = -(f + n) / (f - n);
    m[11] = -1;
    m[14] = -2 * f * n / (f - n);
  } else {
    m[0] = 2 / (r - l);
    m[5] = 2 / (t - b);
    m[10] = -2 / (f - n);
    m[12] = -(r + l) / (r - l);
    m[13] = -(t + b) / (t - b);
    m[14] = -(f + n) / (f - n);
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
GLAPI void GLAPIENTRY glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) { apply(rotation(a, x, y, z), false); }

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

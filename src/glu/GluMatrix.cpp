// src/glu/GluMatrix.cpp — the GLU matrix helpers and strings: gluPerspective, gluLookAt,
// gluOrtho2D, gluPickMatrix, gluProject, gluUnProject, gluUnProject4, gluErrorString,
// gluGetString (GLU 1.3 §4, §2).
// The arithmetic follows SGI's GLU as Debian ships it (gluLookAt in float, the others in
// double) so the matrices come out bit-identical.
#include <GL/glu.h>

#include <cmath>

using std::cos;
using std::sin;
using std::sqrt;

namespace {

void normalize(float v[3]) {
  const float r = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (r == 0.0f) return;
  v[0] /= r;
  v[1] /= r;
  v[2] /= r;
}

void cross(const float a[3], const float b[3], float out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// out = m * in, m column-major.
void multMatrixVec(const GLdouble m[16], const GLdouble in[4], GLdouble out[4]) {
  for (int i = 0; i < 4; ++i)
    out[i] = in[0] * m[0 * 4 + i] + in[1] * m[1 * 4 + i] + in[2] * m[2 * 4 + i] + in[3] * m[3 * 4 + i];
}

// r = a * b, column-major.
void multMatrices(const GLdouble a[16], const GLdouble b[16], GLdouble r[16]) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r[i * 4 + j] = a[0 * 4 + j] * b[i * 4 + 0] + a[1 * 4 + j] * b[i * 4 + 1] + a[2 * 4 + j] * b[i * 4 + 2] +
                     a[3 * 4 + j] * b[i * 4 + 3];
}

// Inverse by cofactors; false if singular.
bool invert(const GLdouble m[16], GLdouble out[16]) {
  double inv[16];
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  const double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  if (det == 0) return false;
  for (int i = 0; i < 16; ++i) out[i] = inv[i] / det;
  return true;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar) {
  const double radians = fovy / 2 * M_PI / 180;
  const double deltaZ = zFar - zNear;
  const double sine = sin(radians);
  if (deltaZ == 0 || sine == 0 || aspect == 0) return;  // GLU leaves the matrix unchanged
  const double cotangent = cos(radians) / sine;
  GLdouble m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  m[0] = cotangent / aspect;
  m[5] = cotangent;
  m[10] = -(zFar + zNear) / deltaZ;
  m[11] = -1;
  m[14] = -2 * zNear * zFar / deltaZ;
  m[15] = 0;
  glMultMatrixd(m);
}

GLAPI void GLAPIENTRY gluLookAt(GLdouble eyex, GLdouble eyey, GLdouble eyez, GLdouble centerx, GLdouble centery,
                                GLdouble centerz, GLdouble upx, GLdouble upy, GLdouble upz) {
  float forward[3] = {float(centerx - eyex), float(centery - eyey), float(centerz - eyez)};
  float up[3] = {float(upx), float(upy), float(upz)};
  float side[3];
  normalize(forward);
  cross(forward, up, side);  // side = forward x up
  normalize(side);
  cross(side, forward, up);  // up = side x forward
  GLfloat m[16] = {side[0], up[0], -forward[0], 0, side[1], up[1], -forward[1], 0,
                   side[2], up[2], -forward[2], 0, 0,       0,     0,           1};
  glMultMatrixf(m);
  glTranslated(-eyex, -eyey, -eyez);
}

GLAPI void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
  glOrtho(left, right, bottom, top, -1, 1);
}

GLAPI GLint GLAPIENTRY gluProject(GLdouble objx, GLdouble objy, GLdouble objz, const GLdouble model[16],
                                  const GLdouble proj[16], const GLint viewport[4], GLdouble* winx, GLdouble* winy,
                                  GLdouble* winz) {
  GLdouble in[4] = {objx, objy, objz, 1.0}, out[4];
  multMatrixVec(model, in, out);
  multMatrixVec(proj, out, in);
  if (in[3] == 0.0) return GL_FALSE;
  for (int i = 0; i < 3; ++i) in[i] = in[i] / in[3] * 0.5 + 0.5;  // to [0,1]
  *winx = in[0] * viewport[2] + viewport[0];
  *winy = in[1] * viewport[3] + viewport[1];
  *winz = in[2];
  return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject(GLdouble winx, GLdouble winy, GLdouble winz, const GLdouble model[16],
                                    const GLdouble proj[16], const GLint viewport[4], GLdouble* objx,
                                    GLdouble* objy, GLdouble* objz) {
  GLdouble pm[16], inv[16];
  multMatrices(proj, model, pm);  // pm = proj * model
  if (!invert(pm, inv)) return GL_FALSE;
  GLdouble in[4] = {(winx - viewport[0]) / viewport[2], (winy - viewport[1]) / viewport[3], winz, 1.0}, out[4];
  for (int i = 0; i < 3; ++i) in[i] = in[i] * 2 - 1;
  multMatrixVec(inv, in, out);
  if (out[3] == 0.0) return GL_FALSE;
  *objx = out[0] / out[3];
  *objy = out[1] / out[3];
  *objz = out[2] / out[3];
  return GL_TRUE;
}

// GLU 1.3 §4.2: the inverse of gluUnProject with an explicit clip w and depth range; the result
// is not divided by w (objW returns it).
GLAPI GLint GLAPIENTRY gluUnProject4(GLdouble winx, GLdouble winy, GLdouble winz, GLdouble clipw,
                                     const GLdouble model[16], const GLdouble proj[16], const GLint viewport[4],
                                     GLdouble nearVal, GLdouble farVal, GLdouble* objx, GLdouble* objy,
                                     GLdouble* objz, GLdouble* objw) {
  GLdouble pm[16], inv[16];
  multMatrices(proj, model, pm);
  if (!invert(pm, inv)) return GL_FALSE;
  GLdouble in[4] = {(winx - viewport[0]) / viewport[2], (winy - viewport[1]) / viewport[3],
                    (winz - nearVal) / (farVal - nearVal), clipw},
           out[4];
  for (int i = 0; i < 3; ++i) in[i] = in[i] * 2 - 1;
  multMatrixVec(inv, in, out);
  if (out[3] == 0.0) return GL_FALSE;
  *objx = out[0];
  *objy = out[1];
  *objz = out[2];
  *objw = out[3];
  return GL_TRUE;
}

// GLU 1.3 §4.1: a projection that maps the deltax x deltay region centred at (x, y) of the
// viewport onto the whole viewport, multiplied onto the current matrix (translate, then scale,
// in float as SGI's GLU issues them). A non-positive region changes nothing.
GLAPI void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble deltax, GLdouble deltay, GLint viewport[4]) {
  if (deltax <= 0 || deltay <= 0) return;
  glTranslatef(GLfloat((viewport[2] - 2 * (x - viewport[0])) / deltax),
               GLfloat((viewport[3] - 2 * (y - viewport[1])) / deltay), 0);
  glScalef(GLfloat(viewport[2] / deltax), GLfloat(viewport[3] / deltay), 1.0f);
}

GLAPI const GLubyte* GLAPIENTRY gluErrorString(GLenum code) {
  const char* s = nullptr;
  switch (code) {
    case GL_NO_ERROR: s = "no error"; break;
    case GL_INVALID_ENUM: s = "invalid enumerant"; break;
    case GL_INVALID_VALUE: s = "invalid value"; break;
    case GL_INVALID_OPERATION: s = "invalid operation"; break;
    case GL_STACK_OVERFLOW: s = "stack overflow"; break;
    case GL_STACK_UNDERFLOW: s = "stack underflow"; break;
    case GL_OUT_OF_MEMORY: s = "out of memory"; break;
    case GL_TABLE_TOO_LARGE: s = "table too large"; break;
    case GLU_INVALID_ENUM: s = "invalid enumerant"; break;
    case GLU_INVALID_VALUE: s = "invalid value"; break;
    case GLU_OUT_OF_MEMORY: s = "out of memory"; break;
    case GLU_INVALID_OPERATION: s = "invalid operation"; break;
    default: break;
  }
  return reinterpret_cast<const GLubyte*>(s);
}

GLAPI const GLubyte* GLAPIENTRY gluGetString(GLenum name) {
  switch (name) {
    case GLU_VERSION: return reinterpret_cast<const GLubyte*>("1.3");
    case GLU_EXTENSIONS: return reinterpret_cast<const GLubyte*>("");
    default: return nullptr;
  }
}

}  // extern "C"

// src/state/dlist/ListEval.cpp — glMap1 / glMap2 inside a display list (GL 1.5 §5.4, §5.1):
// the control points are copied at compile time, tightly (stride = the target's component
// count), and replayed with those strides. Arguments the command rejects (target, order,
// stride) copy nothing, so bad input never reads past the application's array; the command
// raises its error when the list executes.
#include "generated/ListOps.h"
#include "state/dlist/ListBuilder.h"

namespace gl_compat::dlist {
namespace {

// Components per control point (table 5.1), 0 for a target that is not a map.
int mapComponents(GLenum target) {
  switch (target) {
    case GL_MAP1_INDEX: case GL_MAP2_INDEX:
    case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: return 3;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: return 4;
    default: return 0;
  }
}

// Orders above this are copied as nothing (every implementation's MAX_EVAL_ORDER is below it).
constexpr GLint kMaxCopiedOrder = 64;

template <typename T>
void putMap1(ListBuilder& b, GLenum target, GLint stride, GLint order, const T* points) {
  const int k = mapComponents(target);
  const bool ok = points && k && order >= 1 && order <= kMaxCopiedOrder && stride >= k;
  b.put<GLint>(ok ? k : stride);
  b.put<GLint>(order);
  if (!ok) return b.putArray<T>(points, 0, 0);
  b.put<uint32_t>(uint32_t(order * k));
  const size_t at = (b.code.size() + 7) & ~size_t(7);
  b.code.resize(at + size_t(order * k) * sizeof(T));
  for (GLint i = 0; i < order; ++i)
    std::memcpy(b.code.data() + at + size_t(i * k) * sizeof(T), points + size_t(i) * size_t(stride), size_t(k) * sizeof(T));
}

template <typename T>
void putMap2(ListBuilder& b, GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2, GLint vstride,
             GLint vorder, const T* points) {
  const int k = mapComponents(target);
  const bool ok = points && k && uorder >= 1 && uorder <= kMaxCopiedOrder && vorder >= 1 &&
                  vorder <= kMaxCopiedOrder && ustride >= k && vstride >= k;
  b.put<T>(u1), b.put<T>(u2);
  b.put<GLint>(ok ? vorder * k : ustride);
  b.put<GLint>(uorder);
  b.put<T>(v1), b.put<T>(v2);
  b.put<GLint>(ok ? k : vstride);
  b.put<GLint>(vorder);
  if (!ok) return b.putArray<T>(points, 0, 0);
  const size_t n = size_t(uorder) * size_t(vorder) * size_t(k);
  b.put<uint32_t>(uint32_t(n));
  const size_t at = (b.code.size() + 7) & ~size_t(7);
  b.code.resize(at + n * sizeof(T));
  T* out = reinterpret_cast<T*>(b.code.data() + at);
  for (GLint i = 0; i < uorder; ++i)
    for (GLint j = 0; j < vorder; ++j)
      std::memcpy(out + (size_t(i) * size_t(vorder) + size_t(j)) * size_t(k),
                  points + size_t(i) * size_t(ustride) + size_t(j) * size_t(vstride), size_t(k) * sizeof(T));
}

}  // namespace

void compile_glMap1f(ListBuilder& b, GLenum a0, GLfloat a1, GLfloat a2, GLint a3, GLint a4, const GLfloat* a5) {
  b.op(Op::glMap1f);
  b.put(a0), b.put(a1), b.put(a2);
  putMap1(b, a0, a3, a4, a5);
}
void replay_glMap1f(ListReader& r, int) {
  const GLenum t = r.get<GLenum>();
  const GLfloat u1 = r.get<GLfloat>(), u2 = r.get<GLfloat>();
  const GLint stride = r.get<GLint>(), order = r.get<GLint>();
  const GLfloat* p = r.getArray<GLfloat>();
  gl_compat_exec_glMap1f(t, u1, u2, stride, order, p);
}

void compile_glMap1d(ListBuilder& b, GLenum a0, GLdouble a1, GLdouble a2, GLint a3, GLint a4, const GLdouble* a5) {
  b.op(Op::glMap1d);
  b.put(a0), b.put(a1), b.put(a2);
  putMap1(b, a0, a3, a4, a5);
}
void replay_glMap1d(ListReader& r, int) {
  const GLenum t = r.get<GLenum>();
  const GLdouble u1 = r.get<GLdouble>(), u2 = r.get<GLdouble>();
  const GLint stride = r.get<GLint>(), order = r.get<GLint>();
  const GLdouble* p = r.getArray<GLdouble>();
  gl_compat_exec_glMap1d(t, u1, u2, stride, order, p);
}

void compile_glMap2f(ListBuilder& b, GLenum a0, GLfloat a1, GLfloat a2, GLint a3, GLint a4, GLfloat a5, GLfloat a6,
                     GLint a7, GLint a8, const GLfloat* a9) {
  b.op(Op::glMap2f);
  b.put(a0);
  putMap2(b, a0, a1, a2, a3, a4, a5, a6, a7, a8, a9);
}
void replay_glMap2f(ListReader& r, int) {
  const GLenum t = r.get<GLenum>();
  const GLfloat u1 = r.get<GLfloat>(), u2 = r.get<GLfloat>();
  const GLint us = r.get<GLint>(), uo = r.get<GLint>();
  const GLfloat v1 = r.get<GLfloat>(), v2 = r.get<GLfloat>();
  const GLint vs = r.get<GLint>(), vo = r.get<GLint>();
  const GLfloat* p = r.getArray<GLfloat>();
  gl_compat_exec_glMap2f(t, u1, u2, us, uo, v1, v2, vs, vo, p);
}

void compile_glMap2d(ListBuilder& b, GLenum a0, GLdouble a1, GLdouble a2, GLint a3, GLint a4, GLdouble a5,
                     GLdouble a6, GLint a7, GLint a8, const GLdouble* a9) {
  b.op(Op::glMap2d);
  b.put(a0);
  putMap2(b, a0, a1, a2, a3, a4, a5, a6, a7, a8, a9);
}
void replay_glMap2d(ListReader& r, int) {
  const GLenum t = r.get<GLenum>();
  const GLdouble u1 = r.get<GLdouble>(), u2 = r.get<GLdouble>();
  const GLint us = r.get<GLint>(), uo = r.get<GLint>();
  const GLdouble v1 = r.get<GLdouble>(), v2 = r.get<GLdouble>();
  const GLint vs = r.get<GLint>(), vo = r.get<GLint>();
  const GLdouble* p = r.getArray<GLdouble>();
  gl_compat_exec_glMap2d(t, u1, u2, us, uo, v1, v2, vs, vo, p);
}

}  // namespace gl_compat::dlist

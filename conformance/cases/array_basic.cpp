// conformance/cases/array_basic.cpp — vertex arrays and buffer objects (issue 7): array types
// and sizes, strides, interleaved formats, glDrawElements/glDrawRangeElements/glMultiDraw*, and
// buffer objects with offsets, each against the reference.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include "CaseUtil.h"

namespace {
// A fan of 8 triangles round (32, 32) with colours that vary per vertex.
void fanData(float* v, float* c) {
  static const float ring[9][2] = {{32, 32}, {60, 32}, {52, 52}, {32, 60}, {12, 52}, {4, 32}, {12, 12}, {32, 4}, {52, 12}};
  for (int i = 0; i < 9; ++i) {
    v[2 * i] = ring[i][0];
    v[2 * i + 1] = ring[i][1];
    c[4 * i] = float(i) / 8.0f;
    c[4 * i + 1] = 1.0f - float(i) / 8.0f;
    c[4 * i + 2] = float(i % 3) / 2.0f;
    c[4 * i + 3] = 1.0f;
  }
}
const GLushort kFanIdx[] = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 7, 0, 7, 8, 0, 8, 1};
}  // namespace

CONF_CASE(array_short_vertex_ubyte_color_strided, "arrays", 64, 64) {
  conf::pixelOrtho(64, 64);
  float v[18], c[36];
  fanData(v, c);
  struct Vtx { GLshort p[3]; GLshort pad; GLubyte col[4]; } d[9];
  for (int i = 0; i < 9; ++i) {
    d[i].p[0] = GLshort(v[2 * i]), d[i].p[1] = GLshort(v[2 * i + 1]), d[i].p[2] = 0, d[i].pad = 0;
    for (int k = 0; k < 4; ++k) d[i].col[k] = GLubyte(c[4 * i + k] * 255.0f);
  }
  glVertexPointer(3, GL_SHORT, sizeof(Vtx), d[0].p);
  glColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Vtx), d[0].col);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawElements(GL_TRIANGLES, 24, GL_UNSIGNED_SHORT, kFanIdx);
}

CONF_CASE(array_double_float_multidraw, "arrays", 64, 64) {
  conf::pixelOrtho(64, 64);
  float v[18], c[36];
  fanData(v, c);
  double dv[18];
  for (int i = 0; i < 18; ++i) dv[i] = v[i];
  glVertexPointer(2, GL_DOUBLE, 0, dv);
  glColorPointer(4, GL_FLOAT, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  const GLint first[] = {0, 3};
  const GLsizei count[] = {3, 6};
  glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 2);
  const GLsizei ec[] = {6, 6};
  const void* ei[] = {kFanIdx + 6, kFanIdx + 15};
  glMultiDrawElements(GL_TRIANGLES, ec, GL_UNSIGNED_SHORT, ei, 2);
}

CONF_CASE(array_interleaved_c4ub_v3f_quads, "arrays", 64, 64) {
  conf::pixelOrtho(64, 64);
  struct { GLubyte c[4]; float v[3]; } d[8] = {
      {{255, 0, 0, 255}, {2, 2, 0}},   {{0, 255, 0, 255}, {30, 3, 0}},  {{0, 0, 255, 255}, {29, 30, 0}},
      {{255, 255, 0, 255}, {3, 29, 0}}, {{0, 255, 255, 255}, {34, 34, 0}}, {{255, 0, 255, 255}, {62, 33, 0}},
      {{128, 64, 32, 255}, {61, 62, 0}}, {{32, 64, 128, 255}, {33, 61, 0}}};
  glInterleavedArrays(GL_C4UB_V3F, 0, d);
  glDrawArrays(GL_QUADS, 0, 8);
}

CONF_CASE(buffer_offsets_draw_elements, "buffers arrays", 64, 64) {
  conf::pixelOrtho(64, 64);
  float v[18], c[36];
  fanData(v, c);
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  glBufferData(GL_ARRAY_BUFFER, 64 + sizeof v + sizeof c, nullptr, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 64, sizeof v, v);
  glBufferSubData(GL_ARRAY_BUFFER, 64 + sizeof v, sizeof c, c);
  glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(64));
  glColorPointer(4, GL_FLOAT, 0, reinterpret_cast<const void*>(64 + sizeof v));
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof kFanIdx, kFanIdx, GL_STATIC_DRAW);
  glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(0));
  glDrawRangeElements(GL_TRIANGLES, 0, 8, 12, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(24));
}

CONF_CASE(buffer_mapped_write_then_draw, "buffers", 64, 64) {
  conf::pixelOrtho(64, 64);
  float v[18], c[36];
  fanData(v, c);
  GLuint b;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, sizeof v + sizeof c, nullptr, GL_DYNAMIC_DRAW);
  float* p = static_cast<float*>(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
  if (p) {
    for (int i = 0; i < 18; ++i) p[i] = v[i];
    for (int i = 0; i < 36; ++i) p[18 + i] = c[i];
  }
  conf::record("unmap", glUnmapBuffer(GL_ARRAY_BUFFER));
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glColorPointer(4, GL_FLOAT, 0, reinterpret_cast<const void*>(sizeof v));
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawElements(GL_TRIANGLES, 24, GL_UNSIGNED_SHORT, kFanIdx);
  GLint size = 0;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  conf::record("size", size);
}

CONF_CASE(buffer_state_queries, "buffers", 8, 8) {
  GLuint b[2];
  glGenBuffers(2, b);
  conf::record("is_before_bind", glIsBuffer(b[0]));
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  conf::record("is_after_bind", glIsBuffer(b[0]));
  glVertexPointer(3, GL_FLOAT, 16, reinterpret_cast<const void*>(4));
  GLint v = -1;
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
  conf::record("vertex_binding", v);
  glBufferData(GL_ARRAY_BUFFER, -1, nullptr, GL_STATIC_DRAW);
  conf::record("neg_size_error", glGetError());
  glDeleteBuffers(1, &b[0]);
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
  conf::record("vertex_binding_after_delete", v);
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
  conf::record("array_binding_after_delete", v);
  glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &v);
  conf::record("max_client_attrib", v);
}

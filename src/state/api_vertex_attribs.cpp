// src/state/api_vertex_attribs.cpp — glVertex*, glColor*, glTexCoord*, glNormal*, glRect*,
// glEdgeFlag* (GL 1.5 §2.7, §2.9). Integer colours and normals map to floats by table 2.9.
// Written out one function per entry point so each is a real, addressable symbol.
#include "state/api_vertex_impl.h"

using namespace gl_compat;

extern "C" {

GLAPI void GLAPIENTRY glVertex2s(GLshort x, GLshort y) { vertex4f(float(x), float(y), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glVertex2sv(const GLshort* v) { vertex4f(float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glVertex2i(GLint x, GLint y) { vertex4f(float(x), float(y), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glVertex2iv(const GLint* v) { vertex4f(float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glVertex2f(GLfloat x, GLfloat y) { vertex4f(float(x), float(y), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glVertex2fv(const GLfloat* v) { vertex4f(float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glVertex2d(GLdouble x, GLdouble y) { vertex4f(float(x), float(y), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glVertex2dv(const GLdouble* v) { vertex4f(float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glVertex3s(GLshort x, GLshort y, GLshort z) { vertex4f(float(x), float(y), float(z), 1.0f); }
GLAPI void GLAPIENTRY glVertex3sv(const GLshort* v) { vertex4f(float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glVertex3i(GLint x, GLint y, GLint z) { vertex4f(float(x), float(y), float(z), 1.0f); }
GLAPI void GLAPIENTRY glVertex3iv(const GLint* v) { vertex4f(float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) { vertex4f(float(x), float(y), float(z), 1.0f); }
GLAPI void GLAPIENTRY glVertex3fv(const GLfloat* v) { vertex4f(float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glVertex3d(GLdouble x, GLdouble y, GLdouble z) { vertex4f(float(x), float(y), float(z), 1.0f); }
GLAPI void GLAPIENTRY glVertex3dv(const GLdouble* v) { vertex4f(float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w) { vertex4f(float(x), float(y), float(z), float(w)); }
GLAPI void GLAPIENTRY glVertex4sv(const GLshort* v) { vertex4f(float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glVertex4i(GLint x, GLint y, GLint z, GLint w) { vertex4f(float(x), float(y), float(z), float(w)); }
GLAPI void GLAPIENTRY glVertex4iv(const GLint* v) { vertex4f(float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { vertex4f(float(x), float(y), float(z), float(w)); }
GLAPI void GLAPIENTRY glVertex4fv(const GLfloat* v) { vertex4f(float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) { vertex4f(float(x), float(y), float(z), float(w)); }
GLAPI void GLAPIENTRY glVertex4dv(const GLdouble* v) { vertex4f(float(v[0]), float(v[1]), float(v[2]), float(v[3])); }

GLAPI void GLAPIENTRY glColor3b(GLbyte r, GLbyte g, GLbyte b) { color4f((2.0f * float(r) + 1.0f) / 255.0f, (2.0f * float(g) + 1.0f) / 255.0f, (2.0f * float(b) + 1.0f) / 255.0f, 1.0f); }
GLAPI void GLAPIENTRY glColor3bv(const GLbyte* v) { color4f((2.0f * float(v[0]) + 1.0f) / 255.0f, (2.0f * float(v[1]) + 1.0f) / 255.0f, (2.0f * float(v[2]) + 1.0f) / 255.0f, 1.0f); }
GLAPI void GLAPIENTRY glColor3s(GLshort r, GLshort g, GLshort b) { color4f((2.0f * float(r) + 1.0f) / 65535.0f, (2.0f * float(g) + 1.0f) / 65535.0f, (2.0f * float(b) + 1.0f) / 65535.0f, 1.0f); }
GLAPI void GLAPIENTRY glColor3sv(const GLshort* v) { color4f((2.0f * float(v[0]) + 1.0f) / 65535.0f, (2.0f * float(v[1]) + 1.0f) / 65535.0f, (2.0f * float(v[2]) + 1.0f) / 65535.0f, 1.0f); }
GLAPI void GLAPIENTRY glColor3i(GLint r, GLint g, GLint b) { color4f(float((2.0 * double(r) + 1.0) / 4294967295.0), float((2.0 * double(g) + 1.0) / 4294967295.0), float((2.0 * double(b) + 1.0) / 4294967295.0), 1.0f); }
GLAPI void GLAPIENTRY glColor3iv(const GLint* v) { color4f(float((2.0 * double(v[0]) + 1.0) / 4294967295.0), float((2.0 * double(v[1]) + 1.0) / 4294967295.0), float((2.0 * double(v[2]) + 1.0) / 4294967295.0), 1.0f); }
GLAPI void GLAPIENTRY glColor3f(GLfloat r, GLfloat g, GLfloat b) { color4f(r, g, b, 1.0f); }
GLAPI void GLAPIENTRY glColor3fv(const GLfloat* v) { color4f(v[0], v[1], v[2], 1.0f); }
GLAPI void GLAPIENTRY glColor3d(GLdouble r, GLdouble g, GLdouble b) { color4f(float(r), float(g), float(b), 1.0f); }
GLAPI void GLAPIENTRY glColor3dv(const GLdouble* v) { color4f(float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glColor3ub(GLubyte r, GLubyte g, GLubyte b) { color4f(float(r) / 255.0f, float(g) / 255.0f, float(b) / 255.0f, 1.0f); }
GLAPI void GLAPIENTRY glColor3ubv(const GLubyte* v) { color4f(float(v[0]) / 255.0f, float(v[1]) / 255.0f, float(v[2]) / 255.0f, 1.0f); }
GLAPI void GLAPIENTRY glColor3us(GLushort r, GLushort g, GLushort b) { color4f(float(r) / 65535.0f, float(g) / 65535.0f, float(b) / 65535.0f, 1.0f); }
GLAPI void GLAPIENTRY glColor3usv(const GLushort* v) { color4f(float(v[0]) / 65535.0f, float(v[1]) / 65535.0f, float(v[2]) / 65535.0f, 1.0f); }
GLAPI void GLAPIENTRY glColor3ui(GLuint r, GLuint g, GLuint b) { color4f(float(double(r) / 4294967295.0), float(double(g) / 4294967295.0), float(double(b) / 4294967295.0), 1.0f); }
GLAPI void GLAPIENTRY glColor3uiv(const GLuint* v) { color4f(float(double(v[0]) / 4294967295.0), float(double(v[1]) / 4294967295.0), float(double(v[2]) / 4294967295.0), 1.0f); }
GLAPI void GLAPIENTRY glColor4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) { color4f((2.0f * float(r) + 1.0f) / 255.0f, (2.0f * float(g) + 1.0f) / 255.0f, (2.0f * float(b) + 1.0f) / 255.0f, (2.0f * float(a) + 1.0f) / 255.0f); }
GLAPI void GLAPIENTRY glColor4bv(const GLbyte* v) { color4f((2.0f * float(v[0]) + 1.0f) / 255.0f, (2.0f * float(v[1]) + 1.0f) / 255.0f, (2.0f * float(v[2]) + 1.0f) / 255.0f, (2.0f * float(v[3]) + 1.0f) / 255.0f); }
GLAPI void GLAPIENTRY glColor4s(GLshort r, GLshort g, GLshort b, GLshort a) { color4f((2.0f * float(r) + 1.0f) / 65535.0f, (2.0f * float(g) + 1.0f) / 65535.0f, (2.0f * float(b) + 1.0f) / 65535.0f, (2.0f * float(a) + 1.0f) / 65535.0f); }
GLAPI void GLAPIENTRY glColor4sv(const GLshort* v) { color4f((2.0f * float(v[0]) + 1.0f) / 65535.0f, (2.0f * float(v[1]) + 1.0f) / 65535.0f, (2.0f * float(v[2]) + 1.0f) / 65535.0f, (2.0f * float(v[3]) + 1.0f) / 65535.0f); }
GLAPI void GLAPIENTRY glColor4i(GLint r, GLint g, GLint b, GLint a) { color4f(float((2.0 * double(r) + 1.0) / 4294967295.0), float((2.0 * double(g) + 1.0) / 4294967295.0), float((2.0 * double(b) + 1.0) / 4294967295.0), float((2.0 * double(a) + 1.0) / 4294967295.0)); }
GLAPI void GLAPIENTRY glColor4iv(const GLint* v) { color4f(float((2.0 * double(v[0]) + 1.0) / 4294967295.0), float((2.0 * double(v[1]) + 1.0) / 4294967295.0), float((2.0 * double(v[2]) + 1.0) / 4294967295.0), float((2.0 * double(v[3]) + 1.0) / 4294967295.0)); }
GLAPI void GLAPIENTRY glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { color4f(r, g, b, a); }
GLAPI void GLAPIENTRY glColor4fv(const GLfloat* v) { color4f(v[0], v[1], v[2], v[3]); }
GLAPI void GLAPIENTRY glColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) { color4f(float(r), float(g), float(b), float(a)); }
GLAPI void GLAPIENTRY glColor4dv(const GLdouble* v) { color4f(float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) { color4f(float(r) / 255.0f, float(g) / 255.0f, float(b) / 255.0f, float(a) / 255.0f); }
GLAPI void GLAPIENTRY glColor4ubv(const GLubyte* v) { color4f(float(v[0]) / 255.0f, float(v[1]) / 255.0f, float(v[2]) / 255.0f, float(v[3]) / 255.0f); }
GLAPI void GLAPIENTRY glColor4us(GLushort r, GLushort g, GLushort b, GLushort a) { color4f(float(r) / 65535.0f, float(g) / 65535.0f, float(b) / 65535.0f, float(a) / 65535.0f); }
GLAPI void GLAPIENTRY glColor4usv(const GLushort* v) { color4f(float(v[0]) / 65535.0f, float(v[1]) / 65535.0f, float(v[2]) / 65535.0f, float(v[3]) / 65535.0f); }
GLAPI void GLAPIENTRY glColor4ui(GLuint r, GLuint g, GLuint b, GLuint a) { color4f(float(double(r) / 4294967295.0), float(double(g) / 4294967295.0), float(double(b) / 4294967295.0), float(double(a) / 4294967295.0)); }
GLAPI void GLAPIENTRY glColor4uiv(const GLuint* v) { color4f(float(double(v[0]) / 4294967295.0), float(double(v[1]) / 4294967295.0), float(double(v[2]) / 4294967295.0), float(double(v[3]) / 4294967295.0)); }

GLAPI void GLAPIENTRY glTexCoord1s(GLshort s) { texCoord4f(0, float(s), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord1sv(const GLshort* v) { texCoord4f(0, float(v[0]), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord1i(GLint s) { texCoord4f(0, float(s), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord1iv(const GLint* v) { texCoord4f(0, float(v[0]), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord1f(GLfloat s) { texCoord4f(0, float(s), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord1fv(const GLfloat* v) { texCoord4f(0, float(v[0]), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord1d(GLdouble s) { texCoord4f(0, float(s), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord1dv(const GLdouble* v) { texCoord4f(0, float(v[0]), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord2s(GLshort s, GLshort t) { texCoord4f(0, float(s), float(t), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord2sv(const GLshort* v) { texCoord4f(0, float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord2i(GLint s, GLint t) { texCoord4f(0, float(s), float(t), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord2iv(const GLint* v) { texCoord4f(0, float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) { texCoord4f(0, float(s), float(t), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord2fv(const GLfloat* v) { texCoord4f(0, float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord2d(GLdouble s, GLdouble t) { texCoord4f(0, float(s), float(t), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord2dv(const GLdouble* v) { texCoord4f(0, float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glTexCoord3s(GLshort s, GLshort t, GLshort r) { texCoord4f(0, float(s), float(t), float(r), 1.0f); }
GLAPI void GLAPIENTRY glTexCoord3sv(const GLshort* v) { texCoord4f(0, float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glTexCoord3i(GLint s, GLint t, GLint r) { texCoord4f(0, float(s), float(t), float(r), 1.0f); }
GLAPI void GLAPIENTRY glTexCoord3iv(const GLint* v) { texCoord4f(0, float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) { texCoord4f(0, float(s), float(t), float(r), 1.0f); }
GLAPI void GLAPIENTRY glTexCoord3fv(const GLfloat* v) { texCoord4f(0, float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glTexCoord3d(GLdouble s, GLdouble t, GLdouble r) { texCoord4f(0, float(s), float(t), float(r), 1.0f); }
GLAPI void GLAPIENTRY glTexCoord3dv(const GLdouble* v) { texCoord4f(0, float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) { texCoord4f(0, float(s), float(t), float(r), float(q)); }
GLAPI void GLAPIENTRY glTexCoord4sv(const GLshort* v) { texCoord4f(0, float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glTexCoord4i(GLint s, GLint t, GLint r, GLint q) { texCoord4f(0, float(s), float(t), float(r), float(q)); }
GLAPI void GLAPIENTRY glTexCoord4iv(const GLint* v) { texCoord4f(0, float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) { texCoord4f(0, float(s), float(t), float(r), float(q)); }
GLAPI void GLAPIENTRY glTexCoord4fv(const GLfloat* v) { texCoord4f(0, float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) { texCoord4f(0, float(s), float(t), float(r), float(q)); }
GLAPI void GLAPIENTRY glTexCoord4dv(const GLdouble* v) { texCoord4f(0, float(v[0]), float(v[1]), float(v[2]), float(v[3])); }

GLAPI void GLAPIENTRY glNormal3b(GLbyte nx, GLbyte ny, GLbyte nz) { normal3f((2.0f * float(nx) + 1.0f) / 255.0f, (2.0f * float(ny) + 1.0f) / 255.0f, (2.0f * float(nz) + 1.0f) / 255.0f); }
GLAPI void GLAPIENTRY glNormal3bv(const GLbyte* v) { normal3f((2.0f * float(v[0]) + 1.0f) / 255.0f, (2.0f * float(v[1]) + 1.0f) / 255.0f, (2.0f * float(v[2]) + 1.0f) / 255.0f); }
GLAPI void GLAPIENTRY glNormal3s(GLshort nx, GLshort ny, GLshort nz) { normal3f((2.0f * float(nx) + 1.0f) / 65535.0f, (2.0f * float(ny) + 1.0f) / 65535.0f, (2.0f * float(nz) + 1.0f) / 65535.0f); }
GLAPI void GLAPIENTRY glNormal3sv(const GLshort* v) { normal3f((2.0f * float(v[0]) + 1.0f) / 65535.0f, (2.0f * float(v[1]) + 1.0f) / 65535.0f, (2.0f * float(v[2]) + 1.0f) / 65535.0f); }
GLAPI void GLAPIENTRY glNormal3i(GLint nx, GLint ny, GLint nz) { normal3f(float((2.0 * double(nx) + 1.0) / 4294967295.0), float((2.0 * double(ny) + 1.0) / 4294967295.0), float((2.0 * double(nz) + 1.0) / 4294967295.0)); }
GLAPI void GLAPIENTRY glNormal3iv(const GLint* v) { normal3f(float((2.0 * double(v[0]) + 1.0) / 4294967295.0), float((2.0 * double(v[1]) + 1.0) / 4294967295.0), float((2.0 * double(v[2]) + 1.0) / 4294967295.0)); }
GLAPI void GLAPIENTRY glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz) { normal3f(nx, ny, nz); }
GLAPI void GLAPIENTRY glNormal3fv(const GLfloat* v) { normal3f(v[0], v[1], v[2]); }
GLAPI void GLAPIENTRY glNormal3d(GLdouble nx, GLdouble ny, GLdouble nz) { normal3f(float(nx), float(ny), float(nz)); }
GLAPI void GLAPIENTRY glNormal3dv(const GLdouble* v) { normal3f(float(v[0]), float(v[1]), float(v[2])); }

GLAPI void GLAPIENTRY glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) { rect4f(float(x1), float(y1), float(x2), float(y2)); }
GLAPI void GLAPIENTRY glRectsv(const GLshort* v1, const GLshort* v2) { rect4f(float(v1[0]), float(v1[1]), float(v2[0]), float(v2[1])); }
GLAPI void GLAPIENTRY glRecti(GLint x1, GLint y1, GLint x2, GLint y2) { rect4f(float(x1), float(y1), float(x2), float(y2)); }
GLAPI void GLAPIENTRY glRectiv(const GLint* v1, const GLint* v2) { rect4f(float(v1[0]), float(v1[1]), float(v2[0]), float(v2[1])); }
GLAPI void GLAPIENTRY glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) { rect4f(float(x1), float(y1), float(x2), float(y2)); }
GLAPI void GLAPIENTRY glRectfv(const GLfloat* v1, const GLfloat* v2) { rect4f(float(v1[0]), float(v1[1]), float(v2[0]), float(v2[1])); }
GLAPI void GLAPIENTRY glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) { rect4f(float(x1), float(y1), float(x2), float(y2)); }
GLAPI void GLAPIENTRY glRectdv(const GLdouble* v1, const GLdouble* v2) { rect4f(float(v1[0]), float(v1[1]), float(v2[0]), float(v2[1])); }

GLAPI void GLAPIENTRY glEdgeFlag(GLboolean flag) { edgeFlag(flag); }
GLAPI void GLAPIENTRY glEdgeFlagv(const GLboolean* flag) { edgeFlag(*flag); }

}  // extern "C"

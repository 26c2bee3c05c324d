// tests/glu/QuadricTrace.cpp — records every GL call the GLU quadrics make, for every shape,
// draw style, normal mode, orientation and texture setting, plus argument edge cases and the
// GLU_ERROR callback. It defines the GL entry points GLU calls itself, so it is linked with a
// GLU and no GL: built once with Debian's libGLU (-lGLU: the executable's definitions satisfy
// the library's undefined gl* symbols) and once with our src/glu/GluQuadric*.cpp. The two
// outputs must be identical, byte for byte (floats printed exactly, as %a).
#include <GL/glu.h>

#include <cstdio>
#include <cstring>

namespace {
FILE* out = stdout;
}

extern "C" {
void glBegin(GLenum m) { std::fprintf(out, "Begin %u\n", m); }
void glEnd(void) { std::fprintf(out, "End\n"); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { std::fprintf(out, "V %a %a %a\n", x, y, z); }
void glVertex2f(GLfloat x, GLfloat y) { std::fprintf(out, "V2 %a %a\n", x, y); }
void glVertex3fv(const GLfloat* v) { std::fprintf(out, "V %a %a %a\n", v[0], v[1], v[2]); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { std::fprintf(out, "N %a %a %a\n", x, y, z); }
void glNormal3fv(const GLfloat* v) { std::fprintf(out, "N %a %a %a\n", v[0], v[1], v[2]); }
void glTexCoord2f(GLfloat s, GLfloat t) { std::fprintf(out, "T %a %a\n", s, t); }
}

namespace {

void GLAPIENTRY onError(GLenum e) { std::fprintf(out, "Error %u\n", e); }

const GLenum kStyles[] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
const GLenum kNormals[] = {GLU_NONE, GLU_FLAT, GLU_SMOOTH};
const GLenum kOrient[] = {GLU_OUTSIDE, GLU_INSIDE};

// SGI's GLU reads per-vertex normal tables it never filled in three combinations (uninitialised
// stack memory: the reference's output varies from run to run), so they are not compared:
// flat normals with GLU_POINT or GLU_SILHOUETTE, for the sphere and the cylinder (measured: the
// sphere's flat silhouette normals differ between runs of the same program).
bool readsUninitialised(const char* shape, GLenum style, GLenum normals) {
  if (normals != GLU_FLAT) return false;
  if (style != GLU_POINT && style != GLU_SILHOUETTE) return false;
  return std::strcmp(shape, "sphere") == 0 || std::strcmp(shape, "cylinder") == 0;
}

template <class F>
void everySetting(const char* shape, F draw) {
  GLUquadric* q = gluNewQuadric();
  gluQuadricCallback(q, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&onError));
  for (GLenum style : kStyles)
    for (GLenum normals : kNormals)
      for (GLenum orient : kOrient)
        for (int tex = 0; tex < 2; ++tex) {
          if (readsUninitialised(shape, style, normals)) continue;
          gluQuadricDrawStyle(q, style);
          gluQuadricNormals(q, normals);
          gluQuadricOrientation(q, orient);
          gluQuadricTexture(q, tex ? GL_TRUE : GL_FALSE);
          std::fprintf(out, "# %s style %u normals %u orientation %u texture %d\n", shape, style, normals, orient, tex);
          draw(q);
        }
  gluDeleteQuadric(q);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && !(out = std::fopen(argv[1], "w"))) return 2;
  // Shapes at ordinary sizes, with every setting. Sphere stacks stay <= slices: SGI's smooth
  // south-pole normal reads the slice table at index `stacks`, unfilled beyond `slices`.
  everySetting("sphere", [](GLUquadric* q) {
    gluSphere(q, 1.0, 8, 5);
    gluSphere(q, 0.75, 7, 7);
    gluSphere(q, 2.5, 3, 2);
    gluSphere(q, 1.0, 16, 1);
  });
  everySetting("cylinder", [](GLUquadric* q) {
    gluCylinder(q, 1.0, 0.5, 2.0, 8, 3);
    gluCylinder(q, 0.0, 1.25, 1.0, 5, 2);   // cone from its apex
    gluCylinder(q, 0.7, 0.7, 3.0, 12, 1);   // straight
    gluCylinder(q, 1.0, 0.0, 0.0, 6, 2);    // flat: zero height
  });
  everySetting("disk", [](GLUquadric* q) {
    gluDisk(q, 0.0, 1.0, 8, 3);
    gluDisk(q, 0.25, 1.5, 7, 2);
    gluDisk(q, 1.0, 1.0, 6, 2);  // zero width
    gluDisk(q, 0.0, 2.0, 3, 1);
  });
  everySetting("partialdisk", [](GLUquadric* q) {
    gluPartialDisk(q, 0.0, 1.0, 8, 3, 30.0, 135.0);
    gluPartialDisk(q, 0.5, 1.0, 6, 2, -45.0, -100.0);  // negative sweep
    gluPartialDisk(q, 0.25, 1.0, 5, 2, 10.0, 400.0);   // beyond 360: whole disk
    gluPartialDisk(q, 0.25, 1.0, 5, 2, 10.0, -360.0);
    gluPartialDisk(q, 1.0, 1.0, 4, 1, 0.0, 90.0);
    gluPartialDisk(q, 0.0, 1.0, 4, 2, 90.0, 0.0);      // zero sweep
  });
  // Argument errors and clamps.
  GLUquadric* q = gluNewQuadric();
  std::fprintf(out, "# errors without a callback\n");
  gluSphere(q, -1.0, 8, 8);
  gluQuadricCallback(q, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&onError));
  std::fprintf(out, "# errors\n");
  gluSphere(q, -1.0, 8, 8);
  gluSphere(q, 1.0, 1, 8);
  gluSphere(q, 1.0, 8, 0);
  gluSphere(q, 0.0, 3, 1);
  gluCylinder(q, -1.0, 1.0, 1.0, 8, 1);
  gluCylinder(q, 1.0, -1.0, 1.0, 8, 1);
  gluCylinder(q, 1.0, 1.0, -1.0, 8, 1);
  gluCylinder(q, 1.0, 1.0, 0.0, 8, 1);
  gluCylinder(q, 0.0, 0.0, 0.0, 8, 1);
  gluCylinder(q, 1.0, 1.0, 1.0, 1, 1);
  gluCylinder(q, 1.0, 1.0, 1.0, 4, 0);
  gluDisk(q, 0.0, 0.0, 8, 1);
  gluDisk(q, -0.5, 1.0, 8, 1);
  gluDisk(q, 1.5, 1.0, 8, 1);
  gluDisk(q, 0.0, 1.0, 1, 1);
  gluDisk(q, 0.0, 1.0, 8, 0);
  gluPartialDisk(q, 0.0, 1.0, 8, 0, 0.0, 90.0);
  gluQuadricDrawStyle(q, GL_TRIANGLES);
  gluQuadricNormals(q, GL_TRIANGLES);
  gluQuadricOrientation(q, GL_TRIANGLES);
  gluQuadricCallback(q, GLU_TESS_BEGIN, nullptr);
  std::fprintf(out, "# large counts clamp\n");
  gluQuadricDrawStyle(q, GLU_FILL);
  gluQuadricTexture(q, GL_TRUE);
  gluSphere(q, 1.0, 300, 250);
  gluCylinder(q, 1.0, 1.0, 1.0, 500, 2);
  gluDisk(q, 0.0, 1.0, 260, 1);
  gluDeleteQuadric(q);
  gluDeleteQuadric(nullptr);
  if (out != stdout) std::fclose(out);
  return 0;
}

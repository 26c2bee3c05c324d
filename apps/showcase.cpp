// apps/showcase.cpp — the main job: renders the built-in showcase scene headless through the
// OSMesa API and writes it to a PNG (path printed on stdout). This scene: smooth and
// flat shaded, depth-tested, interpenetrating, clipped primitives of every polygon mode.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

void cube() {
  // Six faces as GL_QUADS, each with its own corner colours.
  static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  glBegin(GL_QUADS);
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 4; ++k) {
      const float* p = v[f[i][k]];
      glColor3f(0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1], 0.5f + 0.5f * p[2]);
      glVertex3fv(p);
    }
  glEnd();
}

void scene(int w, int h) {
  glClearColor(0.08f, 0.09f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, double(w) / h, 1.0, 40.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(4.0, 3.5, 7.0, 0, 0, 0, 0, 1, 0);

  // A ground plane that runs through the near plane: clipped.
  glBegin(GL_QUADS);
  glColor3f(0.15f, 0.35f, 0.20f);
  glVertex3f(-30, -1.5f, -30);
  glColor3f(0.25f, 0.25f, 0.45f);
  glVertex3f(-30, -1.5f, 30);
  glColor3f(0.45f, 0.30f, 0.20f);
  glVertex3f(30, -1.5f, 30);
  glColor3f(0.20f, 0.40f, 0.40f);
  glVertex3f(30, -1.5f, -30);
  glEnd();

  // Two interpenetrating cubes: the depth test draws their intersection.
  glPushMatrix();
  glRotatef(25, 0, 1, 0);
  cube();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.1f, 0.3f, 0.4f);
  glRotatef(40, 1, 1, 0);
  glScalef(0.8f, 0.8f, 0.8f);
  cube();
  glPopMatrix();

  // A flat-shaded triangle fan (a hexagonal umbrella) and a smooth strip ribbon.
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex3f(-2.6f, 1.6f, 0.5f);
  for (int i = 0; i <= 6; ++i) {
    const float a = float(i) * 3.14159265f / 3.0f;
    glColor3f(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), 0.6f);
    glVertex3f(-2.6f + 0.9f * std::cos(a), 1.0f, 0.5f + 0.9f * std::sin(a));
  }
  glEnd();
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 20; ++i) {
    const float t = float(i) / 20.0f, x = -3.0f + 6.0f * t;
    glColor3f(t, 0.2f, 1.0f - t);
    glVertex3f(x, 0.3f * std::sin(6.0f * t) + 2.2f, -2.0f);
    glColor3f(1.0f - t, 0.9f, t);
    glVertex3f(x, 0.3f * std::sin(6.0f * t) + 2.6f, -2.3f);
  }
  glEnd();
  glFinish();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "showcase.png";
  const int w = 640, h = 480;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  std::vector<unsigned char> buf(size_t(w) * h * 4);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h)) {
    std::fprintf(stderr, "showcase: could not create an OSMesa context\n");
    return 1;
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, as image files store it
  scene(w, h);
  auto file = OIIO::ImageOutput::create(out);
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
  if (!file || !file->open(out, spec) || !file->write_image(OIIO::TypeDesc::UINT8, buf.data()) || !file->close()) {
    std::fprintf(stderr, "showcase: could not write %s\n", out.c_str());
    return 1;
  }
  OSMesaDestroyContext(ctx);
  std::printf("%s\n", out.c_str());
  return 0;
}

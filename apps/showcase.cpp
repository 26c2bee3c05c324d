// apps/showcase.cpp — the main job: renders the built-in showcase scene headless through the
// OSMesa API and writes it to a PNG (path printed on stdout). The scene: smooth and flat
// shaded, depth-tested, interpenetrating, clipped primitives of every polygon mode; a
// trilinear-filtered checkerboard ground plane to the horizon (gluBuild2DMipmaps), and a cube
// whose texture is modulated by its vertex colours.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

// A w x w checkerboard with a thin grid, as RGB bytes.
std::vector<unsigned char> checker(int w, int squares) {
  std::vector<unsigned char> img(size_t(w) * w * 3);
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x) {
      const int cs = w / squares;
      const bool dark = ((x / cs) ^ (y / cs)) & 1;
      const bool line = x % cs == 0 || y % cs == 0;
      unsigned char* p = &img[(size_t(y) * w + x) * 3];
      p[0] = line ? 30 : dark ? 60 : 220;
      p[1] = line ? 30 : dark ? 90 : 210;
      p[2] = line ? 40 : dark ? 140 : 190;
    }
  return img;
}

GLuint makeTexture(int w, int squares, bool mipmapped) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  const std::vector<unsigned char> img = checker(w, squares);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (mipmapped) {
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, w, w, GL_RGB, GL_UNSIGNED_BYTE, img.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  } else {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, w, 0, GL_RGB, GL_UNSIGNED_BYTE, img.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  return t;
}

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
      glTexCoord2f(k == 1 || k == 2 ? 1.0f : 0.0f, k >= 2 ? 1.0f : 0.0f);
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

  // A checkerboard ground plane that runs through the near plane (clipped) and out to the
  // horizon: trilinear mipmapping keeps the far squares from aliasing.
  const GLuint ground = makeTexture(256, 8, true), crate = makeTexture(64, 4, false);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, ground);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glBegin(GL_QUADS);
  glColor3f(0.75f, 0.9f, 0.8f);
  glTexCoord2f(0, 0);
  glVertex3f(-30, -1.5f, -30);
  glColor3f(0.8f, 0.8f, 1.0f);
  glTexCoord2f(0, 12);
  glVertex3f(-30, -1.5f, 30);
  glColor3f(1.0f, 0.85f, 0.75f);
  glTexCoord2f(12, 12);
  glVertex3f(30, -1.5f, 30);
  glColor3f(0.8f, 0.95f, 0.95f);
  glTexCoord2f(12, 0);
  glVertex3f(30, -1.5f, -30);
  glEnd();

  // Two interpenetrating cubes: the depth test draws their intersection. The first is
  // textured, its texture modulated by the corner colours.
  glBindTexture(GL_TEXTURE_2D, crate);
  glPushMatrix();
  glRotatef(25, 0, 1, 0);
  cube();
  glPopMatrix();
  glDisable(GL_TEXTURE_2D);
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

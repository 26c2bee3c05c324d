// tests/glut/CheckQuadrants.cpp — ctest glut_subwindows: the composited headless frame of
// GlutSubwindows.c has red, green (top row), blue, yellow (bottom row) quadrants, i.e. each
// subwindow's picture lands at its GLUT position (top-left origin) in its parent.
// Usage: glut_check_quadrants FRAME.png
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  auto in = OIIO::ImageInput::open(argv[1]);
  if (!in || in->spec().width != 64 || in->spec().height != 64) return std::fprintf(stderr, "FAIL: %s\n", argv[1]), 1;
  std::vector<unsigned char> px(64 * 64 * 3);
  in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data());
  const int expect[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}};
  int failures = 0;
  for (int q = 0; q < 4; ++q) {
    const int x = (q % 2) * 32 + 16, y = (q / 2) * 32 + 16;  // top-down rows in the PNG
    const unsigned char* p = &px[size_t(y * 64 + x) * 3];
    if (p[0] != expect[q][0] || p[1] != expect[q][1] || p[2] != expect[q][2]) {
      std::fprintf(stderr, "FAIL: quadrant %d is %d,%d,%d\n", q, p[0], p[1], p[2]);
      ++failures;
    }
  }
  if (!failures) std::printf("glut subwindows: four quadrants as laid out\n");
  return failures ? 1 : 0;
}

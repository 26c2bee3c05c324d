// tests/glut/CompareWindow.cpp — the window test's comparison: the screenshot XGetImage took of
// the GLUT window (binary PPM) must equal the headless frame (PNG) in every pixel's RGB.
// Usage: glut_compare_window SHOT.ppm FRAME.png
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  std::ifstream f(argv[1], std::ios::binary);
  std::string magic;
  int w = 0, h = 0, maxv = 0;
  f >> magic >> w >> h >> maxv;
  f.get();
  if (magic != "P6" || w <= 0 || h <= 0 || w > 8192 || h > 8192 || maxv != 255) {
    std::fprintf(stderr, "FAIL: %s is not a binary PPM\n", argv[1]);
    return 1;
  }
  std::vector<unsigned char> shot(size_t(w) * size_t(h) * 3);
  f.read(reinterpret_cast<char*>(shot.data()), std::streamsize(shot.size()));
  if (!f) return std::fprintf(stderr, "FAIL: %s is short\n", argv[1]), 1;
  auto in = OIIO::ImageInput::open(argv[2]);
  if (!in) return std::fprintf(stderr, "FAIL: cannot read %s\n", argv[2]), 1;
  const OIIO::ImageSpec spec = in->spec();
  if (spec.width != w || spec.height != h) {
    std::fprintf(stderr, "FAIL: window %dx%d, headless frame %dx%d\n", w, h, spec.width, spec.height);
    return 1;
  }
  std::vector<unsigned char> frame(size_t(w) * size_t(h) * 3);
  in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, frame.data());
  size_t differ = 0, nonBackground = 0;
  for (size_t i = 0; i < frame.size(); i += 3) {
    if (shot[i] != frame[i] || shot[i + 1] != frame[i + 1] || shot[i + 2] != frame[i + 2]) ++differ;
    if (frame[i] != frame[0] || frame[i + 1] != frame[1] || frame[i + 2] != frame[2]) ++nonBackground;
  }
  std::printf("window %dx%d: %zu of %zu pixels differ from the headless frame; %zu drawn pixels\n", w, h,
              differ, frame.size() / 3, nonBackground);
  if (nonBackground == 0) return std::fprintf(stderr, "FAIL: the frame is empty\n"), 1;
  return differ == 0 ? 0 : 1;
}

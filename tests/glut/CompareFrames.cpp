// tests/glut/CompareFrames.cpp — the dual test's comparison (ctest glut_dual): frames of the same
// GLUT program rendered headless by gl_compat and by the same GLUT library built against Debian's
// OSMesa (llvmpipe). Both must exist with the same size and content; pixels may differ only along
// edges: at most MAXFRAC of the pixels by more than THRESHOLD in a channel.
// Usage: glut_compare_frames OURS.png REF.png [THRESHOLD=8] [MAXFRAC=0.01]
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

static bool load(const char* path, int& w, int& h, std::vector<unsigned char>& px) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return false;
  w = in->spec().width;
  h = in->spec().height;
  px.resize(size_t(w) * size_t(h) * 3);
  return in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data());
}

int main(int argc, char** argv) {
  if (argc < 3) return 2;
  const int threshold = argc > 3 ? std::atoi(argv[3]) : 8;
  const double maxFrac = argc > 4 ? std::atof(argv[4]) : 0.01;
  int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
  std::vector<unsigned char> a, b;
  if (!load(argv[1], w1, h1, a) || !load(argv[2], w2, h2, b)) return std::fprintf(stderr, "FAIL: cannot read\n"), 1;
  if (w1 != w2 || h1 != h2) return std::fprintf(stderr, "FAIL: sizes differ\n"), 1;
  size_t over = 0;
  int maxDiff = 0;
  for (size_t i = 0; i < a.size(); i += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[i + size_t(c)]) - int(b[i + size_t(c)])));
    maxDiff = std::max(maxDiff, d);
    if (d > threshold) ++over;
  }
  const size_t n = a.size() / 3;
  std::printf("%s vs %s: max channel difference %d, %zu of %zu pixels over %d\n", argv[1], argv[2], maxDiff, over,
              n, threshold);
  return double(over) <= maxFrac * double(n) ? 0 : 1;
}

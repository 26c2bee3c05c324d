// demos/CheckFrames.cpp — the demos' headless smoke check (ctest demo_NAME_headless): every frame
// a demo wrote exists at the expected size and shows a scene, not a cleared or broken buffer:
// at least 64 distinct colours, no colour covering more than 90 % of the frame, the help line's
// text colour (glutBitmapString, DemoCommon.h's 255,255,217) in the top 56 rows, and the
// animation moving between the first and last frame.
// Usage: demo_check_frames W H FRAME.png [FRAME.png]...
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace {

bool load(const char* path, int w, int h, std::vector<unsigned char>& px) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return std::fprintf(stderr, "FAIL: cannot read %s\n", path), false;
  if (in->spec().width != w || in->spec().height != h)
    return std::fprintf(stderr, "FAIL: %s is %dx%d, not %dx%d\n", path, in->spec().width, in->spec().height, w, h),
           false;
  px.resize(size_t(w) * size_t(h) * 3);
  return in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return std::fprintf(stderr, "usage: demo_check_frames W H FRAME.png...\n"), 2;
  const int w = std::atoi(argv[1]), h = std::atoi(argv[2]);
  if (w <= 0 || h <= 0 || w > 8192 || h > 8192) return 2;
  std::vector<std::vector<unsigned char>> frames;
  bool ok = true;
  for (int a = 3; a < argc; ++a) {
    std::vector<unsigned char> px;
    if (!load(argv[a], w, h, px)) return 1;
    std::map<unsigned, long> counts;
    long text = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const unsigned char* p = &px[(size_t(y) * w + x) * 3];
        ++counts[unsigned(p[0]) << 16 | unsigned(p[1]) << 8 | p[2]];
        text += y < 56 && p[0] == 255 && p[1] == 255 && p[2] == 217;  // top-down rows
      }
    long top = 0;
    for (const auto& [c, n] : counts) top = std::max(top, n);
    std::printf("%s: %zu colours, the commonest on %.1f %% of the frame, %ld help-text pixels\n", argv[a],
                counts.size(), 100.0 * double(top) / (double(w) * h), text);
    if (counts.size() < 64 || double(top) > 0.9 * double(w) * h) {
      std::fprintf(stderr, "FAIL: %s does not look like a scene\n", argv[a]);
      ok = false;
    }
    if (text < 50) {
      std::fprintf(stderr, "FAIL: %s has no help line\n", argv[a]);
      ok = false;
    }
    frames.push_back(std::move(px));
  }
  if (frames.size() > 1 && frames.front() == frames.back()) {
    std::fprintf(stderr, "FAIL: the first and last frames are identical (no animation)\n");
    ok = false;
  }
  return ok ? 0 : 1;
}

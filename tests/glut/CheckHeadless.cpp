// tests/glut/CheckHeadless.cpp — the headless GLUT test (ctest glut_headless). Runs GlutDemo
// twice with GL_COMPAT_HEADLESS=3, a 16 ms virtual clock and the scripted input "1:key:s;
// 2:menu:7", then checks:
//  - three PNGs per run, 64×48, identical between the runs (the virtual clock makes them
//    deterministic);
//  - content: frame 0's background is the blue clear colour, the triangle's centre is not;
//    frames 1 and 2 have the red background the 's' key chose; frame 2 (after the menu
//    entry) has a white triangle; frame 0 and 1 differ inside the triangle's sweep (the timer
//    turned it);
//  - the callback log: reshape 64 48 first at time 0, displays, timers at 16 and 32 ms, the key
//    at frame 1 (time 16) with the pointer at 0,0, the menu value 7 at frame 2.
// Usage: glut_check_headless DEMO WORKDIR
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

static int failures = 0;
#define CHECK(cond, ...)                          \
  do {                                            \
    if (!(cond)) {                                \
      std::fprintf(stderr, "FAIL: " __VA_ARGS__); \
      std::fprintf(stderr, "\n");                 \
      ++failures;                                 \
    }                                             \
  } while (0)

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> px;  // RGBA, top row first
  const unsigned char* at(int x, int y) const { return &px[(size_t(y) * size_t(w) + size_t(x)) * 4]; }
};

static bool load(const std::string& path, Image& img) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return false;
  const OIIO::ImageSpec& spec = in->spec();
  img.w = spec.width;
  img.h = spec.height;
  if (spec.nchannels != 4) return false;
  img.px.resize(size_t(img.w) * size_t(img.h) * 4);
  return in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, img.px.data());
}

static std::string run(const std::string& demo, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "log.txt").string();
  const std::string cmd = "cd '" + dir.string() + "' && GL_COMPAT_HEADLESS=3 GL_COMPAT_CLOCK_MS=16 "
                          "GL_COMPAT_INPUT='1:key:s;2:menu:7;2:special:up;2:mouse:0,down,10,20' "
                          "GL_COMPAT_OUTPUT='frame%03d.png' '" +
                          demo + "' > '" + log + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  CHECK(rc == 0, "%s exited with %d", demo.c_str(), rc);
  std::ifstream f(log);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

static bool near(const unsigned char* p, int r, int g, int b) {
  return std::abs(p[0] - r) <= 2 && std::abs(p[1] - g) <= 2 && std::abs(p[2] - b) <= 2;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DEMO WORKDIR\n", argv[0]);
    return 2;
  }
  const fs::path work = argv[2];
  const std::string logA = run(argv[1], work / "a");
  const std::string logB = run(argv[1], work / "b");
  CHECK(logA == logB, "the two runs logged different callbacks");
  std::printf("callback log:\n%s", logA.c_str());
  const char* expected[] = {"0 reshape 64 48", "0 display", "16 key 115 0 0 mods 0", "16 timer 1",
                            "16 display", "32 menu 7", "32 special 101 0 0", "32 mouse 0 0 10 20",
                            "32 timer 2", "32 display"};
  size_t pos = 0;
  for (const char* e : expected) {
    const size_t at = logA.find(std::string(e) + "\n", pos);
    CHECK(at != std::string::npos, "log lacks '%s' (in order)", e);
    if (at != std::string::npos) pos = at;
  }
  Image a[3], b[3];
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame%03d.png", i);
    const bool okA = load((work / "a" / name).string(), a[i]), okB = load((work / "b" / name).string(), b[i]);
    CHECK(okA && okB, "frame %d missing or not RGBA", i);
    if (!okA || !okB) return 1;
    CHECK(a[i].w == 64 && a[i].h == 48, "frame %d is %dx%d, not 64x48", i, a[i].w, a[i].h);
    CHECK(a[i].px == b[i].px, "frame %d differs between two runs", i);
  }
  CHECK(!fs::exists(work / "a" / "frame003.png"), "more than 3 frames written");
  // Background at a corner; blue 0.1,0.2,0.6 → 26,51,153; red 0.6,0.1,0.1 → 153,26,26.
  CHECK(near(a[0].at(1, 1), 26, 51, 153), "frame 0 background is not blue");
  CHECK(near(a[1].at(1, 1), 153, 26, 26), "frame 1 background is not red after 's'");
  CHECK(near(a[2].at(1, 1), 153, 26, 26), "frame 2 background is not red");
  // The triangle covers the centre (row 24 from the top ~ y=0 in the ortho view).
  CHECK(!near(a[0].at(32, 26), 26, 51, 153), "frame 0 has no triangle at the centre");
  CHECK(near(a[2].at(32, 26), 255, 255, 255), "frame 2's triangle is not white after menu 7");
  CHECK(a[0].px != a[1].px, "frame 0 and 1 are the same (the timer did not animate)");
  // The lit cube (upper right) differs from the background.
  CHECK(!near(a[0].at(50, 12), 26, 51, 153), "frame 0 has no cube at the upper right");
  // Bad input never crashes: malformed events are skipped, a pattern with other conversions than
  // one %d is refused (the default is used), the frames are still written.
  {
    const fs::path dir = work / "bad";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string cmd = "cd '" + dir.string() + "' && GL_COMPAT_HEADLESS=2 GL_COMPAT_CLOCK_MS=x "
                            "GL_COMPAT_INPUT='x;5:bogus;1:mouse:9,down;1:key:;1:special:f99;:;1:menu:99;1:reshape:0,0;"
                            "1:wheel:a,b,c,d;;1:motion:1' GL_COMPAT_OUTPUT='%s%n%d.png' '" +
                            std::string(argv[1]) + "' > log.txt 2>&1";
    CHECK(std::system(cmd.c_str()) == 0, "the program failed on malformed GL_COMPAT_* values");
    CHECK(fs::exists(dir / "frame001.png"), "frames not written with the default pattern after a bad one");
  }
  if (failures) std::fprintf(stderr, "%d check(s) failed\n", failures);
  else std::printf("glut headless: all checks passed\n");
  return failures ? 1 : 0;
}

// bench/BenchMain.cpp — one benchmark process: creates an OSMesa context on a size×size RGBA
// buffer, times one scene for N frames and prints the result. Built twice (bench_ours against
// gl_compat, bench_ref against Debian's OSMesa); bench/run_bench.py runs each in its own
// process and compares them. Nothing here depends on which side it is linked with.
//
//   bench_X --scene NAME [--size 1024] [--frames 30] [--warmup 5] [--json] [--ppm FILE]
//   bench_X --list
//
// A frame is glClear(COLOR|DEPTH) + scene draw + glFinish, timed with steady_clock. Covered
// pixels are counted once, untimed, before the timed frames (see countCoveredPixels).
#include "Scenes.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <sys/resource.h>
#ifdef GL_COMPAT_OURS
#include <gl_compat.h>  // per-draw statistics: what our rasterizer ran and skipped
#endif

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace gl_compat::bench {
namespace {

struct Options {
  std::string scene;
  int size = 1024;
  int frames = 30;
  int warmup = 5;
  bool json = false;
  bool list = false;
  std::string ppm;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "bench: %s\nusage: bench --scene NAME [--size N] [--frames N] [--warmup N] "
               "[--json] [--ppm FILE]\n       bench --list\n",
               why);
  std::exit(2);
}

int parseInt(std::string_view s, int lo, const char* what) {
  int v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < lo) usage(what);
  return v;
}

Options parseArgs(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string_view a = argv[i];
    auto value = [&]() -> std::string_view {
      if (i + 1 >= argc) usage("missing value after an option");
      return argv[++i];
    };
    if (a == "--scene") o.scene = value();
    else if (a == "--size") o.size = parseInt(value(), 1, "--size wants an integer >= 1");
    else if (a == "--frames") o.frames = parseInt(value(), 1, "--frames wants an integer >= 1");
    else if (a == "--warmup") o.warmup = parseInt(value(), 0, "--warmup wants an integer >= 0");
    else if (a == "--json") o.json = true;
    else if (a == "--list") o.list = true;
    else if (a == "--ppm") o.ppm = value();
    else usage("unknown option");
  }
  if (!o.list && o.scene.empty()) usage("--scene is required");
  return o;
}

std::string jsonString(const char* s) {
  std::string out = "\"";
  for (const char* p = s ? s : ""; *p; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

const char* glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Pixels the scene writes: render it twice, over two different clear colours, and count pixels
// that differ from the cleared buffer in either pass. A drawn pixel cannot equal both clear
// colours, so no colour the scene happens to produce is mistaken for background. Comparing with
// the buffer as cleared (not with a colour we compute) keeps the count independent of how an
// implementation rounds the clear colour.
long long countCoveredPixels(Scene& scene, const std::vector<uint32_t>& buffer) {
  std::vector<bool> covered(buffer.size(), false);
  const GLfloat clears[2][4] = {{0.0f, 0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f, 1.0f}};
  for (const auto& c : clears) {
    glClearColor(c[0], c[1], c[2], c[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
    const std::vector<uint32_t> cleared = buffer;
    scene.draw();
    glFinish();
    for (size_t i = 0; i < buffer.size(); ++i)
      if (buffer[i] != cleared[i]) covered[i] = true;
  }
  return std::count(covered.begin(), covered.end(), true);
}

// FNV-1a over the final frame: lets the harness see at a glance whether two implementations
// produced the same image (the conformance suite, not the bench, judges differences).
uint64_t imageHash(const std::vector<uint32_t>& buffer) {
  uint64_t h = 1469598103934665603ull;
  for (uint32_t px : buffer) {
    for (int b = 0; b < 4; ++b) {
      h ^= (px >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  return h;
}

bool writePpm(const std::string& path, const std::vector<uint32_t>& buffer, int size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  std::fprintf(f, "P6\n%d %d\n255\n", size, size);
  std::vector<unsigned char> row(static_cast<size_t>(size) * 3);
  for (int y = size - 1; y >= 0; --y) {  // GL rows go bottom-up, PPM rows top-down
    const unsigned char* src =
        reinterpret_cast<const unsigned char*>(buffer.data() + static_cast<size_t>(y) * size);
    for (int x = 0; x < size; ++x)
      for (int k = 0; k < 3; ++k) row[static_cast<size_t>(x) * 3 + k] = src[x * 4 + k];
    std::fwrite(row.data(), 1, row.size(), f);
  }
  return std::fclose(f) == 0;
}

const char* envOrEmpty(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

int run(const Options& opt) {
  if (opt.list) {
    for (const SceneInfo& s : sceneTable())
      std::printf("%.*s\t%.*s\n", static_cast<int>(s.name.size()), s.name.data(),
                  static_cast<int>(s.summary.size()), s.summary.data());
    return 0;
  }
  const SceneInfo* info = findScene(opt.scene);
  if (!info) usage("unknown scene (see --list)");

  using Clock = std::chrono::steady_clock;
  const auto setupStart = Clock::now();
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx) {
    std::fprintf(stderr, "bench: OSMesaCreateContextExt failed\n");
    return 1;
  }
  // The caller's colour buffer, RGBA8; one uint32_t per pixel.
  std::vector<uint32_t> buffer(static_cast<size_t>(opt.size) * opt.size, 0);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, opt.size, opt.size)) {
    std::fprintf(stderr, "bench: OSMesaMakeCurrent failed\n");
    OSMesaDestroyContext(ctx);
    return 1;
  }
  std::unique_ptr<Scene> scene = info->create(opt.size);
  glFinish();
  const double setupMs =
      std::chrono::duration<double, std::milli>(Clock::now() - setupStart).count();

  const long long covered = countCoveredPixels(*scene, buffer);

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  std::vector<double> frameMs;
  frameMs.reserve(static_cast<size_t>(opt.frames));
#ifdef GL_COMPAT_OURS
  gl_compatResetStats();  // the counters then cover exactly the warm-up and timed frames
#endif
  for (int i = 0; i < opt.warmup + opt.frames; ++i) {
    const auto t0 = Clock::now();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene->draw();
    glFinish();
    const auto t1 = Clock::now();
    if (i >= opt.warmup) frameMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  const GLenum glError = glGetError();
#ifdef GL_COMPAT_OURS
  GLCompatStats stats{};
  gl_compatGetStats(&stats);
#endif

  const double med = median(frameMs);
  const double mean = [&] {
    double s = 0;
    for (double v : frameMs) s += v;
    return s / static_cast<double>(frameMs.size());
  }();
  const auto [minIt, maxIt] = std::minmax_element(frameMs.begin(), frameMs.end());
  const long long tris = scene->trianglesPerFrame();
  // Pixels per microsecond is Mpixel/s.
  const double mpix = med > 0 ? static_cast<double>(covered) / (med * 1000.0) : 0.0;
  const double mtri = med > 0 ? static_cast<double>(tris) / (med * 1000.0) : 0.0;
  struct rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const long peakRssKb = ru.ru_maxrss;  // Linux: kilobytes
  const std::string renderer = glString(GL_RENDERER);
  const std::string version = glString(GL_VERSION);
  const std::string vendor = glString(GL_VENDOR);
  const uint64_t hash = imageHash(buffer);

  if (!opt.ppm.empty() && !writePpm(opt.ppm, buffer, opt.size))
    std::fprintf(stderr, "bench: could not write %s\n", opt.ppm.c_str());
  if (glError != GL_NO_ERROR)
    std::fprintf(stderr, "bench: warning: glGetError() = 0x%04x after the frames\n", glError);

  scene.reset();
  OSMesaDestroyContext(ctx);

  if (opt.json) {
    std::string out = "{";
    auto field = [&](const char* k, const std::string& v) {
      if (out.size() > 1) out += ",";
      out += "\"";
      out += k;
      out += "\":";
      out += v;
    };
    auto num = [](double v) {
      char b[64];
      std::snprintf(b, sizeof b, "%.9g", v);
      return std::string(b);
    };
    field("scene", jsonString(opt.scene.c_str()));
    field("size", std::to_string(opt.size));
    field("frames", std::to_string(opt.frames));
    field("warmup", std::to_string(opt.warmup));
    std::string list = "[";
    for (size_t i = 0; i < frameMs.size(); ++i) {
      if (i) list += ',';
      list += num(frameMs[i]);
    }
    field("frame_ms", list + "]");
    field("median_ms", num(med));
    field("mean_ms", num(mean));
    field("min_ms", num(*minIt));
    field("max_ms", num(*maxIt));
    field("covered_pixels", std::to_string(covered));
    field("triangles_per_frame", std::to_string(tris));
    field("mpixels_per_s", num(mpix));
    field("mtriangles_per_s", num(mtri));
    field("setup_ms", num(setupMs));
    field("peak_rss_kb", std::to_string(peakRssKb));
    field("gl_renderer", jsonString(renderer.c_str()));
    field("gl_version", jsonString(version.c_str()));
    field("gl_vendor", jsonString(vendor.c_str()));
    field("gl_error", std::to_string(glError));
    char hb[32];
    std::snprintf(hb, sizeof hb, "\"%016llx\"", static_cast<unsigned long long>(hash));
    field("image_hash", hb);
#ifdef GL_COMPAT_OURS
    {
      // Per frame, averaged over warm-up and timed frames (every frame does the same work).
      const double n = static_cast<double>(opt.warmup + opt.frames);
      std::string st = "{";
      auto stat = [&](const char* k, unsigned long long v) {
        if (st.size() > 1) st += ',';
        st += jsonString(k);
        st += ':';
        st += num(static_cast<double>(v) / n);
      };
      stat("draws", stats.draws);
      stat("trianglesIn", stats.trianglesIn);
      stat("trianglesClipped", stats.trianglesClipped);
      stat("trianglesCulled", stats.trianglesCulled);
      stat("trianglesDegenerate", stats.trianglesDegenerate);
      stat("trianglesRasterized", stats.trianglesRasterized);
      stat("quadsShaded", stats.quadsShaded);
      stat("fragmentsShaded", stats.fragmentsShaded);
      stat("fragmentsWritten", stats.fragmentsWritten);
      stat("depthTests", stats.depthTests);
      stat("perspectiveQuads", stats.perspectiveQuads);
      stat("genericPathDraws", stats.genericPathDraws);
      field("gl_compat_stats_per_frame", st + "}");
    }
#endif
    std::string env = "{";
    for (const char* k : {"GL_COMPAT_THREADS", "GL_COMPAT_PROFILE", "GL_COMPAT_GENERIC",
                          "LP_NUM_THREADS", "GALLIUM_DRIVER", "GALLIVM_PERF"}) {
      if (!std::getenv(k)) continue;
      if (env.size() > 1) env += ",";
      env += jsonString(k);
      env += ':';
      env += jsonString(envOrEmpty(k));
    }
    field("env", env + "}");
    std::printf("%s}\n", out.c_str());
  } else {
    std::printf("%s %dx%d on %s: median %.3f ms/frame (min %.3f, max %.3f) over %d frames, "
                "%lld px covered, %.1f Mpixel/s, %.3f Mtri/s, peak RSS %ld kB\n",
                opt.scene.c_str(), opt.size, opt.size, renderer.c_str(), med, *minIt, *maxIt,
                opt.frames, covered, mpix, mtri, peakRssKb);
  }
  return 0;
}

}  // namespace
}  // namespace gl_compat::bench

int main(int argc, char** argv) {
  return gl_compat::bench::run(gl_compat::bench::parseArgs(argc, argv));
}

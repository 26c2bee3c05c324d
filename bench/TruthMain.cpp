// bench/TruthMain.cpp — bench_truth: computes (or loads from its cache) a scene's ground truth
// (Truth.h) and measures rendered images against it. No GL: it reads the scene description
// only, so the truth is the same whichever implementation is judged.
//
//   bench_truth --scene NAME --size N [--cache DIR] [--threads N] [--max-rounds N] [--png FILE]
//               [--image LABEL=FILE.ppm ...] [--against LABEL]
//   bench_truth --selftest      (ctest bench_truth_selftest: the truth against closed forms)
//
// The truth is cached in DIR as truth_NAME_N_DIGEST.tif (float R, G, B, standard error, rounds;
// DIGEST covers everything in the description that decides pixels, so an edited scene is
// recomputed). Prints one JSON object: the truth's achieved error and, per image, RMSE, PSNR,
// mean and max absolute error against the truth in units of 1/255, and the difference against
// the --against image (normally llvmpipe's). Images are read with OpenImageIO.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "SceneDesc.h"
#include "Truth.h"

namespace gl_compat::bench {
namespace {

struct Options {
  std::string scene, cache = ".", png, against;
  int size = 512, threads = 0, maxRounds = 64;
  std::vector<std::pair<std::string, std::string>> images;
  bool selftest = false;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "bench_truth: %s\nusage: bench_truth --scene NAME --size N [--cache DIR] [--threads N] "
               "[--max-rounds N] [--png FILE] [--image LABEL=FILE ...] [--against LABEL]\n",
               why);
  std::exit(2);
}

Options parseArgs(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage("missing value after an option");
      return argv[++i];
    };
    auto integer = [&](int lo, int hi) {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || n < lo || n > hi) usage("bad integer");
      return static_cast<int>(n);
    };
    if (a == "--selftest") o.selftest = true;
    else if (a == "--scene") o.scene = value();
    else if (a == "--size") o.size = integer(1, 8192);
    else if (a == "--cache") o.cache = value();
    else if (a == "--threads") o.threads = integer(0, 64);
    else if (a == "--max-rounds") o.maxRounds = integer(2, 65535);
    else if (a == "--png") o.png = value();
    else if (a == "--against") o.against = value();
    else if (a == "--image") {
      const std::string v = value();
      const size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0) usage("--image wants LABEL=FILE");
      o.images.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else usage("unknown option");
  }
  if (o.scene.empty() && !o.selftest) usage("--scene is required");
  return o;
}

std::string num(double v) {
  if (!std::isfinite(v)) return v > 0 ? "1e999" : "null";  // 1e999 parses as Infinity in Python
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

constexpr int kChannels = 5;  // R, G, B, standard error, rounds

bool loadCache(const std::string& path, int size, TruthImage& img) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return false;
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width != size || spec.height != size || spec.nchannels != kChannels) return false;
  std::vector<float> all(static_cast<size_t>(size) * size * kChannels);
  if (!in->read_image(0, 0, 0, kChannels, OIIO::TypeDesc::FLOAT, all.data())) return false;
  img.size = size;
  img.rgb.resize(static_cast<size_t>(size) * size * 3);
  img.se.resize(static_cast<size_t>(size) * size);
  img.rounds.resize(static_cast<size_t>(size) * size);
  for (size_t p = 0; p < img.se.size(); ++p) {
    for (int c = 0; c < 3; ++c) img.rgb[p * 3 + c] = all[p * kChannels + c];
    img.se[p] = all[p * kChannels + 3];
    img.rounds[p] = static_cast<uint16_t>(all[p * kChannels + 4]);
  }
  return true;
}

bool saveCache(const std::string& path, const TruthImage& img) {
  const size_t n = img.se.size();
  std::vector<float> all(n * kChannels);
  for (size_t p = 0; p < n; ++p) {
    for (int c = 0; c < 3; ++c) all[p * kChannels + c] = img.rgb[p * 3 + c];
    all[p * kChannels + 3] = img.se[p];
    all[p * kChannels + 4] = img.rounds[p];
  }
  const std::string tmp = path + ".tmp.tif";  // renamed into place: a killed run leaves no torn cache
  auto out = OIIO::ImageOutput::create(tmp);
  if (!out) return false;
  OIIO::ImageSpec spec(img.size, img.size, kChannels, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "SE", "rounds"};
  if (!out->open(tmp, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, all.data()) || !out->close()) return false;
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

bool savePng(const std::string& path, const TruthImage& img) {
  std::vector<uint8_t> px(img.rgb.size());
  for (size_t i = 0; i < px.size(); ++i)
    px[i] = static_cast<uint8_t>(std::lround(std::clamp(img.rgb[i], 0.0f, 1.0f) * 255.0f));
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return false;
  OIIO::ImageSpec spec(img.size, img.size, 3, OIIO::TypeDesc::UINT8);
  return out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, px.data()) && out->close();
}

// RGB bytes, rows top-down; empty on failure or a size mismatch.
std::vector<uint8_t> readImage(const std::string& path, int size, std::string& why) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    why = "cannot open";
    return {};
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width != size || spec.height != size || spec.nchannels < 3) {
    why = "size or channels differ from the truth";
    return {};
  }
  std::vector<uint8_t> px(static_cast<size_t>(size) * size * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data())) {
    why = "read failed";
    return {};
  }
  return px;
}

// The truth against closed forms where the box filter has one: over a pixel inside one
// triangle an affine colour averages to its value at the centre (`quad`, w = 1), and inside one
// texel cell a bilinear reconstruction, a product of affine factors in u and v, does too
// (`magnified`). Pixels straddling the quad's diagonal or a texel-centre line are skipped.
// Tolerance: the target standard error itself, 0.25/255, for every checked pixel (the errors
// measured are below 0.1/255).
int selftest() {
  int failures = 0;
  const TruthImage* cur = nullptr;
  auto check = [&](const char* what, double got, double want, int x, int y) {
    const int n = cur->size;
    const double se = cur->se[static_cast<size_t>(n - 1 - y) * n + x];
    if (std::fabs(got - want) > TruthOptions{}.targetSe && ++failures <= 5)
      std::fprintf(stderr, "selftest %s: pixel (%d,%d) truth %.6f, closed form %.6f, standard error %.2g\n", what, x,
                   y, got, want, se);
  };
  constexpr int n = 32;
  long long checked = 0;
  {
    SceneDesc d;
    describeScene("quad", n, d);
    const TruthImage t = computeTruth(d, TruthOptions{});
    cur = &t;
    // Window positions of the four corners; triangles (0,1,2) and (0,2,3).
    double P[4][2], C[4][3];
    for (int k = 0; k < 4; ++k) {
      P[k][0] = (d.verts[k].pos[0] + 1.0) * 0.5 * n, P[k][1] = (d.verts[k].pos[1] + 1.0) * 0.5 * n;
      for (int c = 0; c < 3; ++c) C[k][c] = d.verts[k].color[c];
    }
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (std::abs(x - y) <= 1) continue;  // the v0–v2 diagonal is x = y here
        const int tri[3] = {0, x > y ? 1 : 2, x > y ? 2 : 3};
        const double px = x + 0.5, py = y + 0.5;
        auto edge = [&](int a, int b) {
          return (P[b][0] - P[a][0]) * (py - P[a][1]) - (px - P[a][0]) * (P[b][1] - P[a][1]);
        };
        const double area = (P[tri[1]][0] - P[tri[0]][0]) * (P[tri[2]][1] - P[tri[0]][1]) -
                            (P[tri[2]][0] - P[tri[0]][0]) * (P[tri[1]][1] - P[tri[0]][1]);
        const double b0 = edge(tri[1], tri[2]) / area, b1 = edge(tri[2], tri[0]) / area, b2 = edge(tri[0], tri[1]) / area;
        const size_t out = static_cast<size_t>(n - 1 - y) * n + x;
        for (int c = 0; c < 3; ++c)
          check("quad", t.rgb[out * 3 + c], b0 * C[tri[0]][c] + b1 * C[tri[1]][c] + b2 * C[tri[2]][c], x, y);
        ++checked;
      }
  }
  {
    SceneDesc d;
    describeScene("magnified", n, d);
    const TruthImage t = computeTruth(d, TruthOptions{});
    cur = &t;
    const int tn = d.texture.size;
    const double s0 = d.verts[0].tex[0], s1 = d.verts[1].tex[0], t0 = d.verts[0].tex[1], t1 = d.verts[2].tex[1];
    auto texel = [&](int i, int j, int c) {
      uint8_t p[4];
      d.texture.texel(((i % tn) + tn) % tn, ((j % tn) + tn) % tn, p);
      return p[c] / 255.0;
    };
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        // u, v of the pixel's left/right and bottom/top edges: skip if a texel-centre line
        // (integer u or v) crosses it.
        auto uv = [&](double wx, double wy, double& u, double& v) {
          u = (s0 + (s1 - s0) * wx / n) * tn - 0.5, v = (t0 + (t1 - t0) * wy / n) * tn - 0.5;
        };
        double ua, va, ub, vb, u, v;
        uv(x, y, ua, va), uv(x + 1, y + 1, ub, vb), uv(x + 0.5, y + 0.5, u, v);
        if (std::floor(ua) != std::floor(ub) || std::floor(va) != std::floor(vb)) continue;
        const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
        const double a = u - i, b = v - j;
        const size_t out = static_cast<size_t>(n - 1 - y) * n + x;
        for (int c = 0; c < 3; ++c)
          check("magnified", t.rgb[out * 3 + c],
                (1 - a) * (1 - b) * texel(i, j, c) + a * (1 - b) * texel(i + 1, j, c) + (1 - a) * b * texel(i, j + 1, c) +
                    a * b * texel(i + 1, j + 1, c),
                x, y);
        ++checked;
      }
  }
  std::printf("bench_truth selftest: %lld pixels checked, %d wrong\n", checked, failures);
  return failures == 0 && checked > 500 ? 0 : 1;
}

int run(const Options& o) {
  if (o.selftest) return selftest();
  SceneDesc d;
  if (!describeScene(o.scene, o.size, d)) usage("unknown scene (it has no description)");
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(describeDigest(d)));
  const std::string cachePath = o.cache + "/truth_" + o.scene + "_" + std::to_string(o.size) + "_" + digest + "_v" +
                                std::to_string(kTruthVersion) + "_r" +
                                std::to_string(o.maxRounds) + ".tif";
  TruthImage truth;
  bool cached = loadCache(cachePath, o.size, truth);
  double computeS = 0;
  if (cached) {
    std::ifstream f(cachePath + ".seconds");
    f >> computeS;
  } else {
    TruthOptions topt;
    topt.threads = o.threads;
    topt.maxRounds = o.maxRounds;
    const auto t0 = std::chrono::steady_clock::now();
    int lastPct = -1;
    truth = computeTruth(d, topt, [&](int done, int total) {
      const int pct = done * 10 / total;
      if (pct != lastPct) {
        lastPct = pct;
        std::fprintf(stderr, "bench_truth: %s %d²: %d%%\n", o.scene.c_str(), o.size, pct * 10);
      }
    });
    computeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!saveCache(cachePath, truth)) std::fprintf(stderr, "bench_truth: could not write %s\n", cachePath.c_str());
    std::ofstream(cachePath + ".seconds") << computeS << "\n";
  }
  if (!o.png.empty() && !savePng(o.png, truth)) std::fprintf(stderr, "bench_truth: could not write %s\n", o.png.c_str());

  // The truth's own error: its per-pixel standard errors, and the RMSE of the best possible
  // 8-bit image (the truth rounded), the floor no implementation can go below.
  const size_t npx = truth.se.size();
  const TruthOptions defaults;
  double seMax = 0, seSq = 0, roundsSum = 0, quantSq = 0;
  long long atTarget = 0, atCap = 0;
  int roundsMax = 0;
  for (size_t p = 0; p < npx; ++p) {
    seMax = std::max(seMax, static_cast<double>(truth.se[p]));
    seSq += static_cast<double>(truth.se[p]) * truth.se[p];
    atTarget += truth.se[p] <= defaults.targetSe;
    roundsSum += truth.rounds[p];
    roundsMax = std::max(roundsMax, static_cast<int>(truth.rounds[p]));
    atCap += truth.rounds[p] >= o.maxRounds;
    for (int c = 0; c < 3; ++c) {
      const double v = truth.rgb[p * 3 + c] * 255.0;
      quantSq += (std::nearbyint(v) - v) * (std::nearbyint(v) - v);
    }
  }
  std::string out = "{\"scene\":\"" + o.scene + "\",\"size\":" + std::to_string(o.size) + ",\"digest\":\"" + digest +
                    "\",\"cached\":" + (cached ? "true" : "false") + ",\"compute_s\":" + num(computeS) +
                    ",\"cache_file\":\"" + cachePath + "\"";
  out += ",\"truth\":{\"target_se_255\":" + num(defaults.targetSe * 255) + ",\"se_max_255\":" + num(seMax * 255) +
         ",\"se_rms_255\":" + num(std::sqrt(seSq / npx) * 255) +
         ",\"pixels_at_target\":" + num(static_cast<double>(atTarget) / npx) +
         ",\"pixels_at_cap\":" + std::to_string(atCap) + ",\"samples_per_pixel_mean\":" + num(256.0 * roundsSum / npx) +
         ",\"samples_per_pixel_max\":" + std::to_string(256 * roundsMax) +
         ",\"rmse_8bit_floor_255\":" + num(std::sqrt(quantSq / (3.0 * npx))) + "}";

  // Images against the truth (and against --against).
  std::vector<std::pair<std::string, std::vector<uint8_t>>> images;
  std::string imgJson;
  for (const auto& [label, path] : o.images) {
    std::string why;
    std::vector<uint8_t> px = readImage(path, o.size, why);
    if (!imgJson.empty()) imgJson += ",";
    if (px.empty()) {
      imgJson += "\"" + label + "\":{\"error\":\"" + why + "\"}";
      continue;
    }
    double sq = 0, absSum = 0, mx = 0;
    for (size_t i = 0; i < px.size(); ++i) {
      const double e = px[i] - truth.rgb[i] * 255.0;
      sq += e * e, absSum += std::fabs(e), mx = std::max(mx, std::fabs(e));
    }
    const double rmse = std::sqrt(sq / px.size());
    imgJson += "\"" + label + "\":{\"rmse_255\":" + num(rmse) + ",\"psnr_db\":" + num(20 * std::log10(255.0 / rmse)) +
               ",\"mean_abs_255\":" + num(absSum / px.size()) + ",\"max_abs_255\":" + num(mx) + "}";
    images.emplace_back(label, std::move(px));
  }
  out += ",\"images\":{" + imgJson + "}";
  const std::vector<uint8_t>* base = nullptr;
  for (const auto& [label, px] : images)
    if (label == o.against) base = &px;
  if (base) {
    std::string vs;
    for (const auto& [label, px] : images) {
      double sq = 0;
      int mx = 0;
      long long differ = 0;
      for (size_t p = 0; p < npx; ++p) {
        bool any = false;
        for (int c = 0; c < 3; ++c) {
          const int e = std::abs(px[p * 3 + c] - (*base)[p * 3 + c]);
          sq += e * e, mx = std::max(mx, e), any |= e != 0;
        }
        differ += any;
      }
      if (!vs.empty()) vs += ",";
      vs += "\"" + label + "\":{\"rmse_255\":" + num(std::sqrt(sq / (3.0 * npx))) + ",\"max_abs_255\":" +
            std::to_string(mx) + ",\"pixels_differ\":" + std::to_string(differ) + "}";
    }
    out += ",\"against\":\"" + o.against + "\",\"vs_against\":{" + vs + "}";
  }
  std::printf("%s}\n", out.c_str());
  return 0;
}

}  // namespace
}  // namespace gl_compat::bench

int main(int argc, char** argv) { return gl_compat::bench::run(gl_compat::bench::parseArgs(argc, argv)); }

// conformance/Harness.cpp — main() of conf_ours and conf_ref: renders every registered case into
// files the runner compares (DESIGN.md "Conformance against OSMesa").
//
//   conf_X OUTDIR [--only NAME[,NAME...]] [--list]
//
// One process renders all selected cases, in registration order, each in a fresh OSMesa context
// (RGBA, 24 depth bits, 8 stencil bits) on a width*height*4 GL_UNSIGNED_BYTE buffer cleared to
// conf::kSentinel, depth 1, stencil 0. For every case it writes
//   OUTDIR/NAME.rgba   the buffer as OSMesa holds it: rows bottom-up (OSMesa's default Y_UP)
//   OUTDIR/NAME.edge   (conf_ours only) w*h bytes, 1 where a pixel centre lies within 1/256 px of
//                      an edge of a triangle our rasterizer received — there the two
//                      implementations may legitimately disagree (snapping, fill rule ties)
// and appends one line to OUTDIR/cases.tsv, flushed at once, so that after a crash the runner
// knows which cases finished:
//   NAME \t TAGS \t W \t H [\t KEY=VALUE]...     (recorded values, "%.17g"; glGetError_end last)
// OUTDIR/running.txt names the case being rendered (removed after a clean run), so the runner can
// name the case a crash or a hang happened in. OUTDIR/info.txt holds GL_RENDERER/GL_VERSION/GL_VENDOR of the first context and the
// environment variables that change how either side renders.
//
// Exit status: 0 when every selected case was rendered; 2 for bad usage; 3 when a context cannot
// be created or made current; 4 when an output file cannot be written.
#include <GL/osmesa.h>

#include "Case.h"

#ifdef GL_COMPAT_OURS
#include <gl_compat.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace conf {
namespace {

std::vector<Case>& registry() {
  static std::vector<Case> all;
  return all;
}

// Values recorded by the case currently drawing (null outside draw()).
std::vector<std::pair<std::string, std::string>>* g_recording = nullptr;

std::string formatValue(double v) {
  if (std::isnan(v)) return "nan";  // the sign of a NaN is not part of any GL result
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool validName(const char* s) {
  if (!s || !*s) return false;
  for (; *s; ++s)
    if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_')) return false;
  return true;
}

}  // namespace

int registerCase(const Case& c) {
  registry().push_back(c);
  return static_cast<int>(registry().size());
}

const Case* cases(int* count) {
  if (count) *count = static_cast<int>(registry().size());
  return registry().data();
}

void record(const char* key, double value) {
  if (!g_recording) {
    std::fprintf(stderr, "conf: record(\"%s\") called outside a case's draw()\n", key ? key : "");
    return;
  }
  // Keys become "KEY=VALUE" fields of cases.tsv: keep them to one visible token.
  std::string k((key && *key) ? key : "_");
  for (char& ch : k)
    if (ch == '=' || ch == '\t' || ch == '\n' || ch == ' ') ch = '_';
  for (const auto& kv : *g_recording)
    if (kv.first == k) {
      // Keys are unique within a case (Case.h); a repeat is a case bug the runner must see, so
      // keep both under distinct names rather than silently dropping one.
      std::fprintf(stderr, "conf: key \"%s\" recorded twice\n", k.c_str());
      k += "#dup";
      break;
    }
  g_recording->emplace_back(k, formatValue(value));
}

}  // namespace conf

namespace {

#ifdef GL_COMPAT_OURS
// Near-edge mask: pixel (i,j) is marked when its centre (i+0.5, j+0.5) lies within 1/256 px
// (Euclidean, in double) of one of a triangle's three edge segments. A triangle whose six
// coordinates all lie on the 1/256 grid snaps identically on both sides and marks nothing.
struct EdgeMask {
  int w = 0, h = 0;
  std::vector<unsigned char> bits;
};

constexpr double kEdgeEps = 1.0 / 256.0;

void markSegment(EdgeMask& m, double ax, double ay, double bx, double by) {
  const double eps2 = kEdgeEps * kEdgeEps;
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  // Rows whose centre is within eps of the segment's y range; clamp in double before converting.
  const double ylo = std::clamp(std::min(ay, by) - kEdgeEps - 0.5, -1.0, double(m.h));
  const double yhi = std::clamp(std::max(ay, by) + kEdgeEps - 0.5, -1.0, double(m.h));
  const int j0 = std::max(0, int(std::ceil(ylo))), j1 = std::min(m.h - 1, int(std::floor(yhi)));
  for (int j = j0; j <= j1; ++j) {
    const double yc = j + 0.5;
    // Every point within eps of the segment is within eps (in x) of the part of the segment
    // whose y lies in [yc-eps, yc+eps]: candidates come from that part's x extent, and the exact
    // distance test below decides.
    double xlo, xhi;
    if (dy == 0.0) {
      xlo = std::min(ax, bx);
      xhi = std::max(ax, bx);
    } else {
      const double t0 = std::clamp((yc - kEdgeEps - ay) / dy, 0.0, 1.0);
      const double t1 = std::clamp((yc + kEdgeEps - ay) / dy, 0.0, 1.0);
      const double x0 = ax + t0 * dx, x1 = ax + t1 * dx;
      xlo = std::min(x0, x1);
      xhi = std::max(x0, x1);
    }
    xlo = std::clamp(xlo - kEdgeEps - 0.5 - 1e-9, -1.0, double(m.w));
    xhi = std::clamp(xhi + kEdgeEps - 0.5 + 1e-9, -1.0, double(m.w));
    const int i0 = std::max(0, int(std::ceil(xlo))), i1 = std::min(m.w - 1, int(std::floor(xhi)));
    for (int i = i0; i <= i1; ++i) {
      const double px = i + 0.5;
      double t = len2 > 0.0 ? ((px - ax) * dx + (yc - ay) * dy) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double ex = px - (ax + t * dx), ey = yc - (ay + t * dy);
      // Relaxed atomic stores: the library may call the hook from several raster threads.
      if (ex * ex + ey * ey <= eps2)
        std::atomic_ref<unsigned char>(m.bits[size_t(j) * m.w + i]).store(1, std::memory_order_relaxed);
    }
  }
}

void onTriangle(void* user, const double xy[6]) {
  auto* m = static_cast<EdgeMask*>(user);
  if (!m || m->bits.empty()) return;
  bool onGrid = true;
  for (int k = 0; k < 6; ++k) {
    if (!std::isfinite(xy[k])) return;  // nothing sensible to mark; the images will tell
    const double s = xy[k] * 256.0;
    if (s != std::floor(s)) onGrid = false;
  }
  if (onGrid) return;
  for (int e = 0; e < 3; ++e) {
    const int a = e, b = (e + 1) % 3;
    markSegment(*m, xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1]);
  }
}
#endif

bool writeFile(const std::string& path, const void* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

const char* glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "(null)";
}

void writeInfo(const std::string& outdir) {
  std::string text;
  text += std::string("renderer=") + glString(GL_RENDERER) + "\n";
  text += std::string("version=") + glString(GL_VERSION) + "\n";
  text += std::string("vendor=") + glString(GL_VENDOR) + "\n";
#ifdef GL_COMPAT_OURS
  text += "side=ours\n";
#else
  text += "side=ref\n";
#endif
  // "env.NAME=VALUE" when set, "env.NAME" alone when unset.
  for (const char* name :
       {"GALLIUM_DRIVER", "GALLIVM_PERF", "LP_NUM_THREADS", "GL_COMPAT_PROFILE", "GL_COMPAT_THREADS"}) {
    const char* v = std::getenv(name);
    text += std::string("env.") + name + (v ? std::string("=") + v : std::string()) + "\n";
  }
  if (!writeFile(outdir + "/info.txt", text.data(), text.size())) {
    std::fprintf(stderr, "conf: cannot write %s/info.txt\n", outdir.c_str());
    std::exit(4);
  }
}

int usage() {
  std::fprintf(stderr, "usage: conf OUTDIR [--only NAME[,NAME...]] [--list]\n");
  return 2;
}

}  // namespace

// Whether the space-separated tag list contains `tag`.
static bool hasTag(const char* tags, const char* tag) {
  const std::string t = std::string(" ") + tags + " ";
  return t.find(std::string(" ") + tag + " ") != std::string::npos;
}

int main(int argc, char** argv) {
  std::string outdir;
  std::vector<std::string> only;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      list = true;
    } else if (a == "--only" && i + 1 < argc) {
      const std::string v = argv[++i];
      size_t start = 0;
      while (start <= v.size()) {
        const size_t comma = v.find(',', start);
        const std::string n = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (!n.empty()) only.push_back(n);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else if (!a.empty() && a[0] != '-' && outdir.empty()) {
      outdir = a;
    } else {
      return usage();
    }
  }

  int count = 0;
  const conf::Case* all = conf::cases(&count);

  // Registration problems are case bugs: report them all, refuse to run.
  bool bad = false;
  for (int i = 0; i < count; ++i) {
    if (!conf::validName(all[i].name)) {
      std::fprintf(stderr, "conf: case name \"%s\" is not [a-z0-9_]+\n", all[i].name ? all[i].name : "");
      bad = true;
    }
    if (all[i].width <= 0 || all[i].height <= 0 || all[i].width > 8192 || all[i].height > 8192 || !all[i].draw) {
      std::fprintf(stderr, "conf: case %s has a bad size or no draw function\n", all[i].name);
      bad = true;
    }
    for (int k = 0; k < i; ++k)
      if (all[i].name && all[k].name && std::strcmp(all[i].name, all[k].name) == 0) {
        std::fprintf(stderr, "conf: case name %s registered twice\n", all[i].name);
        bad = true;
      }
  }
  if (bad) return 2;

  std::vector<const conf::Case*> selected;
  for (const std::string& n : only) {
    bool found = false;
    for (int i = 0; i < count; ++i) found |= n == all[i].name;
    if (!found) {
      std::fprintf(stderr, "conf: no case named %s\n", n.c_str());
      return 2;
    }
  }
  for (int i = 0; i < count; ++i)
    if (only.empty() || std::find(only.begin(), only.end(), all[i].name) != only.end())
      selected.push_back(&all[i]);

  if (list) {
    for (const conf::Case* c : selected)
      std::printf("%s\t%s\t%d\t%d\n", c->name, c->tags ? c->tags : "", c->width, c->height);
    return 0;
  }
  if (outdir.empty()) return usage();

  const std::string tsvPath = outdir + "/cases.tsv";
  FILE* tsv = std::fopen(tsvPath.c_str(), "w");
  if (!tsv) {
    std::fprintf(stderr, "conf: cannot write %s (does the directory exist?)\n", tsvPath.c_str());
    return 4;
  }

#ifdef GL_COMPAT_OURS
  EdgeMask edge;
  gl_compatSetTriangleHook(&onTriangle, &edge);
#endif

  bool infoWritten = false;
  if (selected.empty()) {  // still say what renders, from a throwaway 1x1 context
    unsigned char px[4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (ctx && OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, 1, 1)) {
      writeInfo(outdir);
      infoWritten = true;
    }
    if (ctx) OSMesaDestroyContext(ctx);
  }
  const std::string runningPath = outdir + "/running.txt";
  for (const conf::Case* c : selected) {
    const int w = c->width, h = c->height;
    const std::string running = std::string(c->name) + "\n";
    if (!writeFile(runningPath, running.data(), running.size())) {
      std::fprintf(stderr, "conf: cannot write %s\n", runningPath.c_str());
      return 4;
    }
    std::vector<unsigned char> buf(size_t(w) * h * 4);
    // Cases tagged "accum" get an accumulation buffer (16 bits per channel on both sides).
    const int accumBits = hasTag(c->tags, "accum") ? 16 : 0;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accumBits, nullptr);
    if (!ctx) {
      std::fprintf(stderr, "conf: %s: OSMesaCreateContextExt failed\n", c->name);
      return 3;
    }
    if (!OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h)) {
      std::fprintf(stderr, "conf: %s: OSMesaMakeCurrent failed\n", c->name);
      OSMesaDestroyContext(ctx);
      return 3;
    }
    if (!infoWritten) {
      writeInfo(outdir);
      infoWritten = true;
    }

    glClearColor(conf::kSentinel[0] / 255.0f, conf::kSentinel[1] / 255.0f, conf::kSentinel[2] / 255.0f,
                 conf::kSentinel[3] / 255.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    std::vector<std::pair<std::string, std::string>> values;
    conf::g_recording = &values;
#ifdef GL_COMPAT_OURS
    edge.w = w;
    edge.h = h;
    edge.bits.assign(size_t(w) * h, 0);
#endif
    c->draw();
    glFinish();
    conf::record("glGetError_end", double(glGetError()));
    conf::g_recording = nullptr;

    bool ok = writeFile(outdir + "/" + c->name + ".rgba", buf.data(), buf.size());
#ifdef GL_COMPAT_OURS
    ok = ok && writeFile(outdir + "/" + c->name + ".edge", edge.bits.data(), edge.bits.size());
    edge.bits.clear();  // a triangle drawn outside any case marks nothing
#endif
    OSMesaDestroyContext(ctx);
    if (!ok) {
      std::fprintf(stderr, "conf: %s: cannot write its output files into %s\n", c->name, outdir.c_str());
      return 4;
    }

    std::fprintf(tsv, "%s\t%s\t%d\t%d", c->name, c->tags ? c->tags : "", w, h);
    for (const auto& kv : values) std::fprintf(tsv, "\t%s=%s", kv.first.c_str(), kv.second.c_str());
    std::fprintf(tsv, "\n");
    std::fflush(tsv);
  }

#ifdef GL_COMPAT_OURS
  gl_compatSetTriangleHook(nullptr, nullptr);
#endif
  std::remove(runningPath.c_str());
  if (std::fclose(tsv) != 0) {
    std::fprintf(stderr, "conf: cannot write %s\n", tsvPath.c_str());
    return 4;
  }
  return 0;
}

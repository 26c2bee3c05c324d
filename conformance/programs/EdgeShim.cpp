// conformance/programs/EdgeShim.cpp — libconf_program_edges.so, preloaded (LD_PRELOAD) into our
// side's GLUT programs by the runner's program mode (runner_programs.cpp), so program frames get
// the same near-edge mask as the harness's cases (Harness.cpp, DESIGN.md "Conformance against
// OSMesa"): a pixel is marked when its centre lies within 1/256 px of an edge of a triangle our
// rasterizer received, unless all six coordinates of that triangle lie on the 1/256 grid.
//
// The triangles come from gl_compatSetTriangleHook; the shim wraps glutSwapBuffers and, at each
// swap, writes the mask of everything drawn since the previous swap to CONF_EDGE_OUT (a printf
// pattern with one %d: the headless frame, glutGet(GLUT_ELAPSED_TIME) / GL_COMPAT_CLOCK_MS). A
// frame swapped twice keeps its last swap's mask, which is the picture the frame shows. Without
// CONF_EDGE_OUT the shim does nothing but forward the call.
#include <dlfcn.h>

#include <GL/freeglut.h>
#include <gl_compat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

namespace {

constexpr double kEdgeEps = 1.0 / 256.0;

struct State {
  std::mutex mu;
  std::vector<std::array<double, 6>> triangles;  // since the last swap, window coordinates
  std::string pattern;
  int clockMs = 16;
};

State& state() {
  static State s;
  return s;
}

// The harness's rule (Harness.cpp markSegment), restated: rows whose centre is within eps of
// the segment's y range, candidate columns from the part of the segment near that row, then the
// exact distance test.
void markSegment(std::vector<unsigned char>& bits, int w, int h, double ax, double ay, double bx, double by) {
  const double eps2 = kEdgeEps * kEdgeEps;
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  const double ylo = std::clamp(std::min(ay, by) - kEdgeEps - 0.5, -1.0, double(h));
  const double yhi = std::clamp(std::max(ay, by) + kEdgeEps - 0.5, -1.0, double(h));
  const int j0 = std::max(0, int(std::ceil(ylo))), j1 = std::min(h - 1, int(std::floor(yhi)));
  for (int j = j0; j <= j1; ++j) {
    const double yc = j + 0.5;
    double xlo, xhi;
    if (dy == 0.0) {
      xlo = std::min(ax, bx);
      xhi = std::max(ax, bx);
    } else {
      const double t0 = std::clamp((yc - kEdgeEps - ay) / dy, 0.0, 1.0);
      const double t1 = std::clamp((yc + kEdgeEps - ay) / dy, 0.0, 1.0);
      xlo = std::min(ax + t0 * dx, ax + t1 * dx);
      xhi = std::max(ax + t0 * dx, ax + t1 * dx);
    }
    xlo = std::clamp(xlo - kEdgeEps - 0.5 - 1e-9, -1.0, double(w));
    xhi = std::clamp(xhi + kEdgeEps - 0.5 + 1e-9, -1.0, double(w));
    const int i0 = std::max(0, int(std::ceil(xlo))), i1 = std::min(w - 1, int(std::floor(xhi)));
    for (int i = i0; i <= i1; ++i) {
      const double px = i + 0.5;
      double t = len2 > 0.0 ? ((px - ax) * dx + (yc - ay) * dy) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double ex = px - (ax + t * dx), ey = yc - (ay + t * dy);
      if (ex * ex + ey * ey <= eps2) bits[size_t(j) * w + i] = 1;
    }
  }
}

// May run on several raster threads at once.
void onTriangle(void*, const double xy[6]) {
  std::array<double, 6> t;
  bool onGrid = true;
  for (int k = 0; k < 6; ++k) {
    if (!std::isfinite(xy[k])) return;
    t[k] = xy[k];
    const double s = xy[k] * 256.0;
    if (s != std::floor(s)) onGrid = false;
  }
  if (onGrid) return;
  State& s = state();
  std::lock_guard<std::mutex> g(s.mu);
  s.triangles.push_back(t);
}

bool validPattern(const char* p) {
  int conversions = 0;
  for (; *p; ++p) {
    if (*p != '%') continue;
    if (p[1] == '%') {
      ++p;
      continue;
    }
    if (p[1] != 'd') return false;
    ++conversions, ++p;
  }
  return conversions == 1;
}

__attribute__((constructor)) void install() {
  const char* out = std::getenv("CONF_EDGE_OUT");
  if (!out || !*out) return;
  if (!validPattern(out)) {
    std::fprintf(stderr, "conf_program_edges: CONF_EDGE_OUT needs exactly one %%d; no masks written\n");
    return;
  }
  State& s = state();
  s.pattern = out;
  if (const char* c = std::getenv("GL_COMPAT_CLOCK_MS")) s.clockMs = std::max(1, std::atoi(c));
  gl_compatSetTriangleHook(&onTriangle, nullptr);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void glutSwapBuffers(void) {
  using Swap = void (*)(void);
  static const Swap real = reinterpret_cast<Swap>(dlsym(RTLD_NEXT, "glutSwapBuffers"));
  State& s = state();
  if (!s.pattern.empty()) {
    const int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    const int frame = glutGet(GLUT_ELAPSED_TIME) / s.clockMs;
    std::vector<std::array<double, 6>> tris;
    {
      std::lock_guard<std::mutex> g(s.mu);
      tris.swap(s.triangles);
    }
    if (w > 0 && h > 0 && w <= 8192 && h <= 8192) {
      std::vector<unsigned char> bits(size_t(w) * h, 0);
      for (const auto& t : tris)
        for (int e = 0; e < 3; ++e) {
          const int a = e, b = (e + 1) % 3;
          markSegment(bits, w, h, t[2 * a], t[2 * a + 1], t[2 * b], t[2 * b + 1]);
        }
      std::vector<char> name(s.pattern.size() + 32);
      std::snprintf(name.data(), name.size(), s.pattern.c_str(), frame);
      if (FILE* f = std::fopen(name.data(), "wb")) {
        const bool ok = std::fwrite(bits.data(), 1, bits.size(), f) == bits.size();
        if (std::fclose(f) != 0 || !ok) std::fprintf(stderr, "conf_program_edges: cannot write %s\n", name.data());
      } else {
        std::fprintf(stderr, "conf_program_edges: cannot write %s\n", name.data());
      }
    }
  }
  if (real) real();
}

// bench/ListBench.cpp — 100,352 smooth-shaded triangles (a 224x224 grid, 512x512, depth test)
// drawn three ways: immediate mode, a display list of the same calls, and a buffer object with
// glDrawArrays (issue 7: a list or a buffer replays at least as fast as immediate mode). Built
// against gl_compat (list_bench_ours) and Debian's OSMesa (list_bench_ref); prints the median
// frame time of each. Run both in one session: the machines are noisy, compare ratios only.
//   <build>/bench/list_bench_ours ; <build>/bench/list_bench_ref
// Options: --frames N (frames per median, default 15; 1 for a short run under
// valgrind --tool=callgrind), --only immediate|list|buffer (time one way only).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

constexpr int kGrid = 224, kSize = 512;
int gFrames = 15;
constexpr double kTriangles = 2.0 * kGrid * kGrid;

struct Vtx {
  float c[3], p[3];
};

std::vector<Vtx> gridVertices() {
  std::vector<Vtx> v;
  v.reserve(size_t(kGrid) * kGrid * 6);
  auto at = [](int x, int y) {
    return Vtx{{float(x) / kGrid, float(y) / kGrid, 0.5f}, {-1 + 2.0f * x / kGrid, -1 + 2.0f * y / kGrid, 0}};
  };
  for (int y = 0; y < kGrid; ++y)
    for (int x = 0; x < kGrid; ++x)
      for (const auto& [dx, dy] : {std::pair{0, 0}, {1, 0}, {0, 1}, {1, 0}, {1, 1}, {0, 1}}) v.push_back(at(x + dx, y + dy));
  return v;
}

void immediate(const std::vector<Vtx>& v) {
  glBegin(GL_TRIANGLES);
  for (const Vtx& p : v) {
    glColor3fv(p.c);
    glVertex3fv(p.p);
  }
  glEnd();
}

template <typename F>
double medianMs(F draw) {
  std::vector<double> t;
  for (int i = 0; i < gFrames; ++i) {
    const auto a = std::chrono::steady_clock::now();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw();
    glFinish();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// FNV-1a of the colour buffer and the depth buffer after the last frame: each way of drawing
// prints it, so a change to the vertex path can be checked for identical pixels (and the three
// ways against each other).
uint64_t frameHash(const std::vector<unsigned char>& colour, OSMesaContext ctx) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const unsigned char* p, size_t n) {
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  mix(colour.data(), colour.size());
  GLint w = 0, hgt = 0, bytes = 0;
  void* depth = nullptr;
  if (OSMesaGetDepthBuffer(ctx, &w, &hgt, &bytes, &depth) && depth)
    mix(static_cast<const unsigned char*>(depth), size_t(w) * size_t(hgt) * size_t(bytes));
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  const char* only = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) {
      gFrames = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) {
      only = argv[++i];
    } else {
      std::printf("usage: %s [--frames N] [--only immediate|list|buffer]\n", argv[0]);
      return std::strcmp(argv[i], "--help") ? 2 : 0;
    }
  }
  auto wanted = [only](const char* w) { return !only || !std::strcmp(only, w); };
  std::vector<unsigned char> buf(size_t(kSize) * kSize * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kSize, kSize)) return 1;
  glEnable(GL_DEPTH_TEST);
  const std::vector<Vtx> v = gridVertices();
  double imm = 0, list = 0, vbo = 0, compile = 0;
  uint64_t hImm = 0, hList = 0, hVbo = 0;
  if (wanted("immediate")) {
    immediate(v);  // warm-up
    glFinish();
    imm = medianMs([&] { immediate(v); });
    hImm = frameHash(buf, ctx);
  }

  if (wanted("list")) {
    const auto c0 = std::chrono::steady_clock::now();
    glNewList(1, GL_COMPILE);
    immediate(v);
    glEndList();
    compile = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count();
    glCallList(1);
    list = medianMs([] { glCallList(1); });
    hList = frameHash(buf, ctx);
  }

  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vtx)), v.data(), GL_STATIC_DRAW);
  glColorPointer(3, GL_FLOAT, sizeof(Vtx), reinterpret_cast<const void*>(0));
  glVertexPointer(3, GL_FLOAT, sizeof(Vtx), reinterpret_cast<const void*>(sizeof(float) * 3));
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_VERTEX_ARRAY);
  const GLsizei n = GLsizei(v.size());
  if (wanted("buffer")) {
    glDrawArrays(GL_TRIANGLES, 0, n);
    vbo = medianMs([n] { glDrawArrays(GL_TRIANGLES, 0, n); });
    hVbo = frameHash(buf, ctx);
  }

  std::printf("%s\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  std::printf("  immediate     %8.2f ms  %6.2f Mtri/s  frame %016llx\n", imm, kTriangles / imm / 1000,
              (unsigned long long)hImm);
  std::printf("  display list  %8.2f ms  %6.2f Mtri/s  frame %016llx  (compile %.2f ms)\n", list,
              kTriangles / list / 1000, (unsigned long long)hList, compile);
  std::printf("  buffer object %8.2f ms  %6.2f Mtri/s  frame %016llx\n", vbo, kTriangles / vbo / 1000,
              (unsigned long long)hVbo);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return 0;
}

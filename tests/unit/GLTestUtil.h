// tests/unit/GLTestUtil.h — what every unit test shares: an OSMesa context on a caller-owned
// W x H RGBA buffer (with guard bytes around it, so a test can prove nothing was written
// outside), pixel read-back, window-coordinate projection, statistics and a deterministic
// random number generator (identical sequences on every platform and library version).
#pragma once
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gl_compat.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gltest {

// A context made current on its own buffer; destroyed (and released) with the object.
class Context {
 public:
  static constexpr size_t kGuardBytes = 4096;
  static constexpr uint8_t kGuardValue = 0xA5;

  Context(int w, int h, GLint depthBits = 24, GLint stencilBits = 8, GLenum format = OSMESA_RGBA,
          GLint accumBits = 0)
      : w_(w), h_(h), storage_(kGuardBytes * 2 + size_t(w) * size_t(h) * 4, kGuardValue) {
    ctx_ = OSMesaCreateContextExt(format, depthBits, stencilBits, accumBits, nullptr);
    if (ctx_) current_ = OSMesaMakeCurrent(ctx_, pixels(), GL_UNSIGNED_BYTE, w, h) == GL_TRUE;
  }
  ~Context() {
    if (ctx_) {
      if (OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      OSMesaDestroyContext(ctx_);
    }
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  bool ok() const { return ctx_ && current_; }
  OSMesaContext handle() const { return ctx_; }
  int width() const { return w_; }
  int height() const { return h_; }
  uint8_t* pixels() { return storage_.data() + kGuardBytes; }
  void makeCurrent() { current_ = OSMesaMakeCurrent(ctx_, pixels(), GL_UNSIGNED_BYTE, w_, h_) == GL_TRUE; }

  // True if no byte before or after the W x H x 4 buffer was touched.
  bool guardsIntact() const {
    const size_t n = size_t(w_) * size_t(h_) * 4;
    for (size_t i = 0; i < kGuardBytes; ++i)
      if (storage_[i] != kGuardValue || storage_[kGuardBytes + n + i] != kGuardValue) return false;
    return true;
  }

  // The colour buffer through glReadPixels: one uint32 per pixel, bytes R,G,B,A in memory
  // order, row 0 at the bottom (GL window coordinates).
  std::vector<uint32_t> read() const {
    std::vector<uint32_t> px(size_t(w_) * size_t(h_), 0xDEADBEEFu);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return px;
  }

 private:
  int w_, h_;
  std::vector<uint8_t> storage_;
  OSMesaContext ctx_ = nullptr;
  bool current_ = false;
};

// Packs R,G,B,A bytes the way read() returns them.
inline uint32_t rgba(uint8_t r, uint8_t g, uint8_t b, uint8_t a = 255) {
  const uint8_t c[4] = {r, g, b, a};
  uint32_t v;
  std::memcpy(&v, c, 4);
  return v;
}
inline uint8_t channel(uint32_t px, int c) {
  uint8_t b[4];
  std::memcpy(b, &px, 4);
  return b[c];
}

// Projection glOrtho(0,W,0,H,-1,1), identity modelview: object x,y are window x,y.
inline void windowOrtho(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// Statistics after everything queued has been drawn.
inline GLCompatStats stats() {
  glFinish();
  GLCompatStats s{};
  gl_compatGetStats(&s);
  return s;
}

// Sets (value) or unsets (nullptr) an environment variable for the object's lifetime and restores
// what the process had before. Contexts read GL_COMPAT_GENERIC, GL_COMPAT_THREADS ... when they
// are created, so a context made inside the scope keeps the setting.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) saved_ = old;
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~ScopedEnv() {
    if (saved_) setenv(name_.c_str(), saved_->c_str(), 1);
    else unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> saved_;
};

// SplitMix64: the same sequence everywhere (std:: distributions are implementation-defined).
class Rng {
 public:
  explicit Rng(uint64_t seed) : s_(seed) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0,1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  int below(int n) { return int(next() % uint64_t(n)); }

 private:
  uint64_t s_;
};

}  // namespace gltest

namespace gltest {

// The two numerics profiles (gl_compat.h), for value-parameterised tests: both must follow the
// same GL rules; only rounding details may differ.
inline const auto kProfiles = ::testing::Values(GL_COMPAT_PROFILE_EXACT, GL_COMPAT_PROFILE_LLVMPIPE);
inline std::string profileName(const ::testing::TestParamInfo<GLCompatProfile>& i) {
  return i.param == GL_COMPAT_PROFILE_EXACT ? "exact" : "llvmpipe";
}

}  // namespace gltest

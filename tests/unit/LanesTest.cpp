// tests/unit/LanesTest.cpp — the SIMD helpers of raster/Lanes.h whose fast form replaces a
// longer one: packUnorm8 (the fragment pipeline's float -> RGBA8 conversion) must give exactly
// round-half-even(clamp01(v) * 255) with NaN -> 0 (SPEC_NOTES 0) for every input, including
// the k/510 ties, values outside [0, 1], infinities and NaN. This file is built for the
// library's SSE4 baseline (tests/CMakeLists.txt), so the intrinsic path is the one tested.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "GLTestUtil.h"
#include "raster/Lanes.h"

namespace {

namespace hn = gl_compat::lanes::hn;
using gl_compat::lanes::DF;
using gl_compat::lanes::DU;
using gl_compat::lanes::F4;

uint8_t reference(float v) {
  const float c = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
  return uint8_t(std::nearbyint(c * 255.0f));
}

TEST(Lanes, PackUnorm8IsClampRoundForEveryKindOfValue) {
#if !defined(__SSE4_1__)
  GTEST_SKIP() << "built without SSE4.1: only the portable path exists";
#endif
  std::vector<float> values = {0.0f, -0.0f, 1.0f, 0.5f, -1e-30f, 1e-30f, 1.0000001f, 0.99999994f, -1.0f,
                               2.0f, 1e10f, -1e10f, 3e38f, -3e38f, std::numeric_limits<float>::infinity(),
                               -std::numeric_limits<float>::infinity(), std::nanf(""), -std::nanf("")};
  for (int k = 0; k <= 510; ++k) values.push_back(float(k) / 510.0f);  // every tie and its neighbours
  for (int k = 0; k <= 510; ++k) values.push_back(std::nextafter(float(k) / 510.0f, 2.0f));
  gltest::Rng rng(3);
  for (int i = 0; i < 4000; ++i) values.push_back(float(rng.uniform(-0.5, 1.5)));
  size_t checked = 0;
  for (size_t i = 0; i + 3 < values.size() * 4; i += 3) {
    alignas(16) float ch[4][4];
    for (int c = 0; c < 4; ++c)
      for (int l = 0; l < 4; ++l) ch[c][l] = values[(i + size_t(c * 4 + l) * 7) % values.size()];
    const auto px = gl_compat::lanes::packUnorm8(hn::Load(DF(), ch[0]), hn::Load(DF(), ch[1]),
                                                 hn::Load(DF(), ch[2]), hn::Load(DF(), ch[3]));
    alignas(16) uint32_t out[4];
    hn::Store(px, DU(), out);
    for (int l = 0; l < 4; ++l)
      for (int c = 0; c < 4; ++c) {
        const uint8_t got = uint8_t(out[l] >> (8 * c));
        ASSERT_EQ(got, reference(ch[c][l])) << "value " << ch[c][l] << " channel " << c;
        ++checked;
      }
  }
  EXPECT_GT(checked, 20000u);
}

}  // namespace

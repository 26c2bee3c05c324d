// bench/Truth.h — the ground-truth image of a bench scene, independent of every implementation
// under test: the SceneDesc's triangles sampled in double precision, each sample shaded with the
// texture as a continuous function (the scene's analytic pattern, else the bilinear reconstruction
// of the base level), so a pixel is the box-filtered integral of the scene over its footprint.
// Sampling is stratified (rounds of jittered 16x16 grids) and adaptive per pixel until the
// standard error of the pixel's mean (estimated from the spread of the round means, widened by
// Student's t for the few rounds it rests on) is below a target (0.25/255 by default) or a
// round cap.
// Bump kTruthVersion when the method changes: it is part of the cache key.
inline constexpr int kTruthVersion = 2;
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "SceneDesc.h"

namespace gl_compat::bench {

struct TruthOptions {
  int minRounds = 3;       // each round is one jittered 16x16 grid; >= 2 to estimate the error
  int maxRounds = 64;      // the cap: 16,384 samples per pixel
  double targetSe = 0.25 / 255.0;
  int threads = 0;         // 0: std::thread::hardware_concurrency()
};

struct TruthImage {
  int size = 0;
  // size*size pixels, rows top-down (the order of a PPM/PNG file), RGB in [0, 1].
  std::vector<float> rgb;
  std::vector<float> se;       // per pixel: the largest per-channel standard error of the mean
  std::vector<uint16_t> rounds;  // per pixel: rounds of 256 samples taken
};

// Computes the truth of `d` (d.size x d.size). `progress(done, total)` is called from one thread
// now and then with rows finished. The result depends on neither the thread count nor the run.
TruthImage computeTruth(const SceneDesc& d, const TruthOptions& opt,
                        const std::function<void(int, int)>& progress = {});

// The transforms the truth applies, exposed for tests of the truth itself: object position to
// clip coordinates, and the GL_SPHERE_MAP texture coordinates of a vertex (SPEC_NOTES 2).
void truthClip(const SceneDesc& d, const float pos[3], double clip[4]);
void truthSphereMap(const SceneDesc& d, const DescVertex& v, double st[2]);

}  // namespace gl_compat::bench

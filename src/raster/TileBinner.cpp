// src/raster/TileBinner.cpp — see TileBinner.h.
#include "raster/TileBinner.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstring>

namespace gl_compat {

namespace {
constexpr size_t kTexAt = offsetof(Setup, tex), kTailAt = offsetof(Setup, spec);
constexpr size_t kTailBytes = sizeof(Setup) - kTailAt;
static_assert(kTexAt + sizeof(Setup::tex) == kTailAt, "Setup::tex is followed by Setup::spec");
}  // namespace

void TileBinner::add(const Setup& s, const RasterKey& key, CoreFn core, Framebuffer& fb,
                     GLCompatStats& stats) {
  if (!tris_.empty() && (&fb != fb_ || &stats != stats_)) flush();
  fb_ = &fb;
  stats_ = &stats;
  rowShift_ = s.rowParity;  // the same for every triangle of a framebuffer and profile
  const size_t texBytes = texBytesFor(key);
  const size_t at = storeUsed_, bytes = (kTexAt + texBytes + kTailBytes + 7) & ~size_t(7);
  if (at + bytes > storeCap_) {
    const size_t cap = std::max(storeCap_ * 2, size_t(64) * sizeof(Setup));
    std::unique_ptr<uint64_t[]> grown(new uint64_t[cap / 8]);
    if (at) std::memcpy(grown.get(), store_.get(), at);
    store_ = std::move(grown);
    storeCap_ = cap;
  }
  storeUsed_ = at + bytes;
  unsigned char* p = storeBytes() + at;
  const auto* src = reinterpret_cast<const unsigned char*>(&s);
  std::memcpy(p, src, kTexAt + texBytes);
  std::memcpy(p + kTexAt + texBytes, src + kTailAt, kTailBytes);
  tris_.push_back(Tri{key, core, uint32_t(at), uint16_t(texBytes), s.x0, s.y0, s.x1, s.y1});
  pixels_ += uint64_t(s.x1 - s.x0) * uint64_t(s.y1 - s.y0);
  if (tris_.size() >= kMaxTris) flush();
}

size_t TileBinner::unpack(const Tri& t, Setup& s, size_t dirty) const {
  const unsigned char* p = storeBytes() + t.at;
  auto* dst = reinterpret_cast<unsigned char*>(&s);
  std::memcpy(dst, p, kTexAt + t.texBytes);
  if (dirty > t.texBytes) std::memset(dst + kTexAt + t.texBytes, 0, dirty - t.texBytes);
  std::memcpy(dst + kTailAt, p + kTexAt + t.texBytes, kTailBytes);
  return t.texBytes;
}

void TileBinner::shadeTile(uint32_t tile, LocalStats& st) const {
  const int tx0 = int(tile % uint32_t(cols_)) * kTile, ty0 = int(tile / uint32_t(cols_)) * kTile - rowShift_;
  Setup s;  // the shared set-ups stay untouched: each is unpacked here and narrowed to the tile
  size_t dirty = 0;
  for (uint32_t i : bins_[tile]) {
    const Tri& t = tris_[i];
    dirty = unpack(t, s, dirty);
    s.x0 = std::max(s.x0, tx0);
    s.y0 = std::max(s.y0, ty0);
    s.x1 = std::min(s.x1, tx0 + kTile);
    s.y1 = std::min(s.y1, ty0 + kTile);
    t.core(s, *fb_, t.key, st);
  }
}

void TileBinner::flush() {
  if (tris_.empty()) return;
  if (pixels_ < kInlinePixels || pool_.participants() == 1) {
    LocalStats st;
    Setup s;
    size_t dirty = 0;
    for (const Tri& t : tris_) {
      dirty = unpack(t, s, dirty);
      t.core(s, *fb_, t.key, st);
    }
    st.addTo(*stats_);
  } else {
    // Bin in submission order, so each bin lists its triangles in that order.
    cols_ = (fb_->width + kTile - 1) / kTile;
    rows_ = (fb_->height + rowShift_ + kTile - 1) / kTile;
    const size_t tiles = size_t(cols_) * size_t(rows_);
    if (bins_.size() < tiles) bins_.resize(tiles);
    for (uint32_t i = 0; i < uint32_t(tris_.size()); ++i) {
      const Tri& s = tris_[i];  // x0 < x1, y0 < y1, inside the framebuffer (setup's clamp)
      const int c0 = s.x0 / kTile, c1 = (s.x1 - 1) / kTile;
      const int r0 = (s.y0 + rowShift_) / kTile, r1 = (s.y1 - 1 + rowShift_) / kTile;
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          const uint32_t t = uint32_t(r * cols_ + c);
          if (bins_[t].empty()) touched_.push_back(t);
          bins_[t].push_back(i);
        }
      }
    }
    // Which worker shades a tile does not change a pixel; where it is does change the speed.
    // Two workers on neighbouring tiles at the same moment share the cache lines at the tiles'
    // common border on every row, and that ping-pong cost 1.7x per thread here (quad scene,
    // 2 threads: 3.5 ms/frame with one shared tile counter, 2.15 ms with bands). So each
    // worker starts on its own band of rows (tiles in row-major order, cut into equal
    // counts), takes tiles from the front of it, and when its band is done steals from the
    // back of the others', the end farthest from their owners.
    std::sort(touched_.begin(), touched_.end());
    const unsigned P = pool_.participants();
    workerStats_.assign(P, LocalStats{});
    if (bands_.size() < P) bands_ = std::vector<Band>(P);
    const size_t n = touched_.size();
    for (unsigned w = 0; w < P; ++w) bands_[w].set(uint32_t(n * w / P), uint32_t(n * (w + 1) / P));
    const std::function<void(unsigned)> job = [&](unsigned worker) {
      LocalStats st;
      for (uint32_t k; bands_[worker].takeFront(k);) shadeTile(touched_[k], st);
      for (unsigned j = 1; j < P; ++j)
        for (uint32_t k; bands_[(worker + j) % P].takeBack(k);) shadeTile(touched_[k], st);
      workerStats_[worker] = st;
    };
    pool_.run(job);
    for (const LocalStats& st : workerStats_) st.addTo(*stats_);
    for (uint32_t t : touched_) bins_[t].clear();
    touched_.clear();
  }
  tris_.clear();
  storeUsed_ = 0;
  pixels_ = 0;
}

}  // namespace gl_compat

// src/raster/TileBinner.h — multi-threaded rasterization that gives the single-threaded
// pixels (DESIGN.md Numerics: bit-identical whatever the thread count). Set-up triangles are
// kept in submission order; at flush() the framebuffer is cut into kTile x kTile screen tiles,
// each triangle is listed in every tile its candidate rectangle touches, and the workers take
// whole tiles, shading a tile's triangles in submission order with the rectangle narrowed to
// the tile. Tiles are disjoint, so no two threads touch the same pixel, and every pixel sees
// the same fragments in the same order as with one thread. Plane evaluation is per absolute
// pixel, so narrowing the rectangle changes nothing.
#pragma once
#include <gl_compat.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <cstdint>
#include <memory>
#include <vector>

#include "raster/Setup.h"
#include "raster/WorkerPool.h"

namespace gl_compat {

class TileBinner {
 public:
  // Tile edge in pixels: a multiple of 8 (the core's block grid stays aligned) and so even
  // (a 2x2 quad never straddles two tiles). 64 measured best of 32/64/128 (tris8k and quad at
  // 1024x1024, 2 threads).
  static constexpr int kTile = 64;
  static_assert(kTile % 8 == 0);

  explicit TileBinner(unsigned threads) : pool_(threads) {}

  // Keeps one set-up triangle until flush(); draws it at once if the store is full.
  // fb and stats must stay the same until flush().
  void add(const Setup& s, const RasterKey& key, CoreFn core, Framebuffer& fb, GLCompatStats& stats);

  // Shades every kept triangle and adds their counters to the stats given to add().
  void flush();

  // Work other than shading on the same threads (the vertex stage, VertexStage.cpp loadAs):
  // calls fn(w, begin, end) once for each of min(participants, maxParts) contiguous ranges
  // [begin, end) cutting [0, n), w numbering the ranges from 0, and returns when all have
  // returned. Not while flush() runs (both are called from the context's thread only).
  template <class Fn>
  void parallelFor(size_t n, unsigned maxParts, const Fn& fn) {
    const unsigned P = std::min(pool_.participants(), maxParts ? maxParts : 1u);
    if (P <= 1) return fn(0u, size_t(0), n);
    const std::function<void(unsigned)> job = [&](unsigned w) {
      if (w < P) fn(w, n * w / P, n * (w + 1) / P);
    };
    pool_.run(job);
  }

 private:
  // A kept triangle. Its Setup is stored compactly in store_ (pack/unpack below): the bytes
  // before Setup::tex, the planes of the units up to the highest in key.texUnits, and the bytes
  // from Setup::spec on. The unused units' planes (up to 384 of a Setup's ~650 bytes) are never
  // read by a core for this key, and unpack leaves them as a fresh Setup has them (zeros), so
  // the core sees the Setup that was added, bit for bit. sphere_map (9,216 triangles): the
  // kept set-ups shrink from 6.0 MB to 2.9 MB, which add() writes and every tile reads back.
  struct Tri {
    RasterKey key;
    CoreFn core;
    uint32_t at;       // offset of the packed Setup in store_
    uint16_t texBytes;  // bytes of tex planes packed
    int x0, y0, x1, y1;  // the candidate rectangle (binning)
  };
  static size_t texBytesFor(const RasterKey& key) {
    const unsigned units = key.texUnits ? 32u - unsigned(__builtin_clz(unsigned(key.texUnits))) : 0u;
    return units * sizeof(Setup::tex[0]);
  }
  // Copies t's packed Setup into s, whose tex planes past `clean` bytes are zeros; returns the
  // new such bound.
  size_t unpack(const Tri& t, Setup& s, size_t clean) const;
  // A draw's triangles are kept up to this many, then drawn (bounds the memory of huge draws;
  // drawing a prefix first gives the same pixels, as the order per pixel is kept).
  static constexpr size_t kMaxTris = size_t(1) << 15;
  // Below this many candidate pixels in all, waking the workers costs more than it gains:
  // shade on the calling thread, in submission order, exactly as with one thread.
  static constexpr uint64_t kInlinePixels = 16 * 1024;

  void shadeTile(uint32_t tile, LocalStats& st) const;

  WorkerPool pool_;
  std::vector<Tri> tris_;
  // Packed Setups (Tri::at), 8-byte aligned records; grown by hand, as a vector's resize would
  // zero every byte before it is overwritten.
  std::unique_ptr<uint64_t[]> store_;
  size_t storeUsed_ = 0, storeCap_ = 0;  // in bytes
  unsigned char* storeBytes() const { return reinterpret_cast<unsigned char*>(store_.get()); }
  uint64_t pixels_ = 0;  // sum of the kept candidate rectangles' areas
  Framebuffer* fb_ = nullptr;
  GLCompatStats* stats_ = nullptr;
  int cols_ = 0, rows_ = 0;
  // Tile rows start at kTile·r − rowShift_ (Setup::rowParity): tile borders fall between quad
  // rows, so no quad is shaded by two tiles and the counters do not depend on the thread count.
  int rowShift_ = 0;
  std::vector<std::vector<uint32_t>> bins_;  // per tile: indices into tris_, ascending
  std::vector<uint32_t> touched_;            // tiles with a non-empty bin
  std::vector<LocalStats> workerStats_;

  // A worker's range [front, back) of touched_, packed in one atomic word so that the owner
  // (front) and thieves (back) never take the same tile. On its own cache line.
  struct alignas(64) Band {
    std::atomic<uint64_t> range{0};
    void set(uint32_t front, uint32_t back) {
      range.store(uint64_t(front) << 32 | back, std::memory_order_relaxed);
    }
    bool takeFront(uint32_t& k) {
      uint64_t v = range.load(std::memory_order_relaxed);
      do {
        if (uint32_t(v >> 32) >= uint32_t(v)) return false;
      } while (!range.compare_exchange_weak(v, v + (uint64_t(1) << 32), std::memory_order_relaxed));
      k = uint32_t(v >> 32);
      return true;
    }
    bool takeBack(uint32_t& k) {
      uint64_t v = range.load(std::memory_order_relaxed);
      do {
        if (uint32_t(v >> 32) >= uint32_t(v)) return false;
      } while (!range.compare_exchange_weak(v, v - 1, std::memory_order_relaxed));
      k = uint32_t(v) - 1;
      return true;
    }
  };
  std::vector<Band> bands_;
};

}  // namespace gl_compat

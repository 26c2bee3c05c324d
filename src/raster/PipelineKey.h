// src/raster/PipelineKey.h — everything that selects which raster code runs; nothing else.
// Values that don't change the code (colours, reference values, rectangles) are Uniforms.
#pragma once
#include <cstdint>
#include <type_traits>

namespace gl_compat {

enum class DepthFunc : uint8_t { Off = 0, Never, Less, Equal, LEqual, Greater, NotEqual, GEqual, Always };

struct RasterKey {
  DepthFunc depthFunc = DepthFunc::Off;  // Off: no depth read, no depth write
  bool depthWrite = false;               // depth test on and glDepthMask true
  bool depth16 = false;                  // 16-bit depth buffer (else 24 bits in 32)
  bool smooth = true;                    // interpolate colour; false: the provoking vertex's
  bool perspective = true;               // 1/w divide per pixel; false when every w is equal
  uint8_t colorWrite = 0xF;              // glColorMask bits R=1 G=2 B=4 A=8; 0 = no colour write
  // The llvmpipe profile's arithmetic (DESIGN.md Numerics): window y runs down as in gallium,
  // attribute planes are set up in float in the reference's order and evaluated with fused
  // multiply-adds (Rasterizer.cpp, SPEC_NOTES 5.2). false: the exact profile's planes.
  bool llvmpipeNumerics = false;
  // Texture units enabled with a complete texture (bit u = unit u), in the order they chain.
  // 0: no texture coordinate is interpolated and no texel fetched.
  uint8_t texUnits = 0;
  // The per-fragment stages after texturing and around the depth test (GL 1.5 §3.9–4.1.10),
  // bits of FragOp. 0 (every specialised and fused key): none of them runs, and the quad
  // pipeline is the one it was before they existed (early depth, no destination read).
  uint8_t fragOps = 0;
  constexpr bool operator==(const RasterKey&) const = default;
};
static_assert(std::is_trivially_copyable_v<RasterKey>);

namespace FragOp {
inline constexpr uint8_t kColorSum = 1;   // add the secondary colour after texturing (§3.9)
inline constexpr uint8_t kFog = 2;        // fog after the colour sum (§3.10)
inline constexpr uint8_t kAlphaTest = 4;  // alpha test (§4.1.4): depth then runs after texturing
inline constexpr uint8_t kStencil = 8;    // stencil test and ops (§4.1.5), a stencil buffer exists
inline constexpr uint8_t kBlend = 16;     // blending (§4.1.8), not with kLogicOp
inline constexpr uint8_t kLogicOp = 32;   // colour logic op (§4.1.10), replaces blending
// Polygon stipple (§3.5.2): a filled polygon's fragment at window (x, y) is kept only where bit
// (x mod 32, y mod 32) of the pattern is set. Added per triangle by rasterTriangle, never by
// lines, points, bitmaps or pixel rectangles, which the stipple does not apply to.
inline constexpr uint8_t kStipple = 64;
}  // namespace FragOp

}  // namespace gl_compat

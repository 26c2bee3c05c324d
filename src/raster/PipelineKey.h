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
  constexpr bool operator==(const RasterKey&) const = default;
};
static_assert(std::is_trivially_copyable_v<RasterKey>);

}  // namespace gl_compat

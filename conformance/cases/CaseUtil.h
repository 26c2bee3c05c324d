// conformance/cases/CaseUtil.h — helpers shared by the case files (plain GL 1.x, so they
// compile into both programs).
#pragma once
#include "Case.h"

namespace conf {

// Projection so that object coordinates are window coordinates: (x, y) lands at window
// (x, y) in a w x h viewport at the origin; z in [-1, 1] maps to depth [1, 0].
inline void pixelOrtho(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// One byte of a texel pattern: channels ramp over x and y with a per-texel hash, so neighbouring
// texels differ and every value range appears (z and seed vary it for 3D images and for units).
inline unsigned char hashedTexelByte(int x, int y, int z, int c, unsigned seed) {
  unsigned h = unsigned(x) * 73856093u ^ unsigned(y) * 19349663u ^ unsigned(z) * 50331653u ^
               unsigned(c + 1) * 83492791u ^ seed * 2654435761u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  switch (c) {
    case 0: return (unsigned char)(x * 32 + 8 + (h & 15));
    case 1: return (unsigned char)(y * 32 + 8 + ((h >> 4) & 15));
    case 2: return (unsigned char)(h >> 8);
    default: return (unsigned char)(24 + ((h >> 16) % 216));
  }
}

// An axis-aligned rectangle at depth z as one GL_QUADS primitive, counter-clockwise (front-facing
// under pixelOrtho).
inline void rect(float x0, float y0, float x1, float y1, float z = 0.0f) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

// Eye z for a window depth d under pixelOrtho (depth range [0, 1]).
inline float eyeZ(float d) { return 1.0f - 2.0f * d; }

}  // namespace conf

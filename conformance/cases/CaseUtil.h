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

// Eye z for a window depth d under pixelOrtho (depth range [0, 1]).
inline float eyeZ(float d) { return 1.0f - 2.0f * d; }

}  // namespace conf

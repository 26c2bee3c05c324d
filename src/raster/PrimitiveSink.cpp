// src/raster/PrimitiveSink.cpp — culling of the triangles that go to a PrimitiveSink
// (selection and feedback modes, GL 1.5 §5.2-5.3).
#include "raster/PrimitiveSink.h"

#include "raster/Raster.h"

namespace gl_compat {

void sinkTriangle(const RasterState& rs, const WinVertex& v0, const WinVertex& v1, const WinVertex& v2) {
  if (rs.cullFront || rs.cullBack) {
    // Area in GL's y-up orientation (llvmpipe numerics deliver y down: the sign flips).
    const float ex = v0.x - v2.x, ey = v0.y - v2.y, fx = v1.x - v2.x, fy = v1.y - v2.y;
    float det = ex * fy - ey * fx;
    if (rs.key.llvmpipeNumerics) det = -det;
    // §2.14.1 facing; the reference takes a zero area as back-facing whatever glFrontFace
    // says (probed in select mode: degenerate triangles are culled by CULL_FACE BACK with
    // either front face, and kept by FRONT).
    const bool front = det != 0.0f && ((det > 0.0f) == rs.frontIsCCW);
    if (front ? rs.cullFront : rs.cullBack) return;
  }
  const WinVertex* v[3] = {&v0, &v1, &v2};
  rs.sink->primitive(3, v, false);
}

}  // namespace gl_compat

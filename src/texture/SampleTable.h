// src/texture/SampleTable.h — the choice of a SampleQuadFn instance for a built view (DESIGN.md:
// samplers chosen at validation). The tables are split by dims over SampleTable2D.cpp (the
// common case, with REPEAT / CLAMP_TO_EDGE specialisations) and SampleTable13.cpp.
#pragma once
#include "texture/SampleKinds.h"
#include "texture/SamplerView.h"

namespace gl_compat::sample {

// Which instance serves `v` (its dims, filters, wraps, profile, depth and compare already set).
SampleQuadFn selectSampleFn(const SamplerView& v);

// Per-dims tables (index: minFilter, magFilter == Linear, wrap class, arithmetic).
SampleQuadFn sampleFn2D(Filter minF, Filter magF, WrapClass wc, Arith a);
SampleQuadFn sampleFn1D3D(int dims, Filter minF, Filter magF, Arith a);
SampleQuadFn sampleFnDepth(int dims, bool llvm);
SampleQuadFn sampleFnCube(Arith a);  // SampleCube.cpp

// The REPEAT / CLAMP_TO_EDGE 2D instances built for AVX2 (SampleTable2DAvx2.cpp: the same
// operations, so the same bits); nullptr for the generic wrap class. Only call when cpuHasAvx2().
SampleQuadFn sampleFn2DAvx2(Filter minF, Filter magF, WrapClass wc, Arith a);
bool cpuHasAvx2();

// What the reference returns for a view with MAX_LEVEL < BASE_LEVEL and a non-mipmap filter
// (probed, see buildSamplerView): zero in every channel.
void sampleQuadZero(const SamplerView& v, const float (&coord)[3][4], float (&out)[4][4], SampleCounters& k);

}  // namespace gl_compat::sample

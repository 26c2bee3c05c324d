// src/texture/GenerateMipmap.h — GL_GENERATE_MIPMAP (GL 1.4 §3.8.8; SPEC_NOTES 3.6): after an
// image or sub-image of the base level, levels base+1 .. q are rebuilt from the one above.
#pragma once
#include "texture/TextureObject.h"

namespace gl_compat {

// Rebuilds levels base+1 .. min(MAX_LEVEL, base + log2(max size)) of obj, each from the level
// above. The reference blits each level with the driver's own sampler (LINEAR at the new
// level's texel centres, clamped to the edge, util_gen_mipmap), so so do we, in the context's
// profile: llvmpipe's 8-bit sampler gives its r(r(a, b), r(c, d)) rounding (SPEC_NOTES 0), the
// exact profile the float bilinear. Colour formats only; a depth texture keeps its levels.
// Returns false on GL_OUT_OF_MEMORY, leaving the levels as they were.
bool generateMipmaps(TextureObject& obj, int face, bool llvmpipe);

}  // namespace gl_compat

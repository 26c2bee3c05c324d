// src/raster/TextureUniforms.h — the texturing values of a draw (DESIGN.md "uniforms": they do
// not change which code runs): per texture unit the validated sampler and environment program.
// Built by the context's validate(), read by the fragment pipeline through Setup::tex; constant
// for the whole draw (the tile workers read it concurrently).
#pragma once
#include <cstdint>

#include "texture/SamplerView.h"
#include "texture/TexEnv.h"

namespace gl_compat {

inline constexpr int kRasterTexUnits = 8;  // = kMaxTextureUnits (state/GLState.h)

struct TextureUniforms {
  SamplerView view[kRasterTexUnits];
  EnvProgram env[kRasterTexUnits];
};

}  // namespace gl_compat

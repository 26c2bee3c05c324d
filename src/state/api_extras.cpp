// src/state/api_extras.cpp — gl_compat.h's own entry points: profile and statistics.
#include "state/Context.h"

using namespace gl_compat;

extern "C" {

GLAPI void GLAPIENTRY gl_compatSetProfile(GLCompatProfile profile) {
  GLC_CONTEXT_OR_RETURN();
  if (profile != GL_COMPAT_PROFILE_EXACT && profile != GL_COMPAT_PROFILE_LLVMPIPE)
    return ctx->recordError(GL_INVALID_ENUM);
  ctx->profile = profile;
  ctx->markDirty(kDirtyAll);
}

GLAPI GLCompatProfile GLAPIENTRY gl_compatGetProfile(void) {
  GLC_CONTEXT_OR_RETURN(GL_COMPAT_PROFILE_EXACT);
  return ctx->profile;
}

GLAPI void GLAPIENTRY gl_compatGetStats(GLCompatStats* out) {
  GLC_CONTEXT_OR_RETURN();
  ctx->flushVertices();  // held-back quads count as drawn before the query
  if (out) *out = ctx->stats;
}

GLAPI void GLAPIENTRY gl_compatResetStats(void) {
  GLC_CONTEXT_OR_RETURN();
  ctx->flushVertices();
  ctx->stats = GLCompatStats{};
}

}  // extern "C"

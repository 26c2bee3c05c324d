// src/state/api_begin_end.cpp — glBegin/glEnd (GL 1.5 §2.6) and glRect.
#include "state/api_vertex_impl.h"

using namespace gl_compat;

namespace gl_compat {
void rect4f(float x1, float y1, float x2, float y2) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->inBeginEnd = true;
  ctx->beginBatch(GL_POLYGON);
  vertex4f(x1, y1, 0, 1);
  vertex4f(x2, y1, 0, 1);
  vertex4f(x2, y2, 0, 1);
  vertex4f(x1, y2, 0, 1);
  ctx->inBeginEnd = false;
  ctx->flushBatch();
  ctx->batch.clear();
}
}  // namespace gl_compat

extern "C" {

GLAPI void GLAPIENTRY glBegin(GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  if (ctx->insideBeginEnd()) return ctx->recordError(GL_INVALID_OPERATION);
  if (mode > GL_POLYGON) return ctx->recordError(GL_INVALID_ENUM);  // GL_POINTS (0) .. GL_POLYGON (9)
  if (mode != GL_QUADS) ctx->flushVertices();  // held-back quads merge only with quads
  ctx->inBeginEnd = true;
  ctx->beginBatch(mode);
}

GLAPI void GLAPIENTRY glEnd(void) {
  GLC_CONTEXT_OR_RETURN();
  if (!ctx->inBeginEnd) return ctx->recordError(GL_INVALID_OPERATION);
  ctx->inBeginEnd = false;
  ctx->flushBatch();
  ctx->batch.clear();
}

}  // extern "C"

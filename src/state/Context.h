// src/state/Context.h — one GL context: its state, its framebuffer, the vertices of the
// current glBegin/glEnd, the error flag, and the validated draw description derived from
// the state when something is dirty.
#pragma once
#include <GL/gl.h>
#include <gl_compat.h>

#include "raster/Framebuffer.h"
#include "raster/Raster.h"
#include "state/AccumBuffer.h"
#include "state/ArrayState.h"
#include "state/GLState.h"
#include "state/RasterPos.h"
#include "vertex/VertexStage.h"

namespace gl_compat {

class Context {
 public:
  Context(int depthBits, int stencilBits, int accumBits, GLenum osmesaFormat);

  static Context* current();
  static void setCurrent(Context* c);

  // Records the first error since the last glGetError (GL 1.5 §2.5); later ones are dropped.
  void recordError(GLenum e) {
    if (error == GL_NO_ERROR) error = e;
  }
  bool insideBeginEnd() const { return inBeginEnd; }
  void markDirty(uint32_t bits) { dirty |= bits; }

  // Starts the batch of a glBegin: records texture coordinates for the units in use, and
  // normals when lighting or texgen needs them.
  void beginBatch(GLenum mode) {
    batch.clear();
    batch.mode = mode;
    batch.texUnits = 0;
    for (int u = 0; u < kMaxTextureUnits; ++u)
      if (st.tex.units[u].enabled) batch.texUnits = u + 1;
    if (feedbackTexCoords && batch.texUnits == 0) batch.texUnits = 1;  // feedback reports unit 0's
    // Normals per vertex only when a unit in use generates a coordinate from them.
    batch.hasNormals = st.light.lighting != GL_FALSE;
    for (int u = 0; u < batch.texUnits; ++u)
      if (st.tex.units[u].enabled && st.tex.units[u].texGen.needsNormals()) batch.hasNormals = true;
  }
  // Turns dirty state into the VertexState and RasterState a draw consumes.
  void validate();
  uint8_t validateTextures(bool llvmpipe);
  // Draws the batch of the glBegin/glEnd just ended. GL_QUADS batches are held back and
  // merged with the following ones, as Mesa's vbo module merges consecutive glBegin/glEnd
  // pairs of GL_QUADS until the next state change: the reference decides how to split the
  // merged quads (v0-v2, or v1-v3 when any vertex of the merged draw needs clipping,
  // SPEC_NOTES 0), so the merged draw is the unit of that decision here too.
  void flushBatch();
  // Draws the held-back quads (Mesa's FLUSH_VERTICES): called by every command that is not
  // allowed between glBegin and glEnd, before it does anything.
  void flushVertices() {
    if (!pending.pos.empty()) drawPending();
  }
  // Copies the colour buffer into the caller's OSMesa buffer.
  void flushToUser() {
    flushVertices();
    fb.flushToUser();
  }

  GLState st;
  ArrayState arrays;  // client vertex arrays, buffer objects, client attribute stack
  Framebuffer fb;
  AccumBuffer accum;  // when the context was created with accumulation bits (fb.accumBits)
  RasterPosState rasterPos;  // glRasterPos / glWindowPos (api_raster_pos.cpp)
  GLenum osmesaFormat;
  GLenum error = GL_NO_ERROR;
  uint32_t dirty = kDirtyAll;
  bool inBeginEnd = false;
  bool everCurrent = false;
  VertexBatch batch;
  VertexBatch pending;  // merged GL_QUADS not drawn yet
  GLCompatStats stats{};
  void drawPending();
  void draw(const VertexBatch& b);
  GLCompatProfile profile = GL_COMPAT_PROFILE_EXACT;
  bool forceGeneric = false;

  VertexState vertexState;
  RasterState rasterState;
  // drawBatch's per-vertex storage, kept between draws (vertex/VertexStage.h).
  std::shared_ptr<VertexScratch> vertexScratch = makeVertexScratch();

  // Display lists (src/state/dlist/): the list name space, shared with an OSMesa share
  // context, and the list being compiled between glNewList and glEndList (null otherwise).
  // shared_ptr so that this header needs only the declarations.
  std::shared_ptr<struct DisplayLists> lists;
  std::shared_ptr<struct ListBuilder> compiling;
  // Evaluator maps, grids and enables (src/eval/, GL 1.5 §5.1); created on first use.
  std::shared_ptr<struct EvalState> eval;
  // glRenderMode (§5.2-5.3): selection and feedback state (state/SelectFeedback.h), created on
  // first use; feedbackTexCoords: GL_FEEDBACK with a type that reports texture coordinates, so
  // unit 0's are recorded and transformed even when no unit textures.
  GLenum renderMode = GL_RENDER;
  bool feedbackTexCoords = false;
  std::shared_ptr<struct SelectFeedback> selectFeedback;
};

// Records an error on the current context, if there is one (used by generated stubs).
void recordCurrentError(unsigned int error);

// Prints "gl_compat: <what> is not implemented" once per process per text.
void reportMissingOnce(const char* what);

}  // namespace gl_compat

// Entry-point preamble: fetch the context; no context means the call does nothing.
#define GLC_CONTEXT_OR_RETURN(...)                         \
  ::gl_compat::Context* ctx = ::gl_compat::Context::current(); \
  if (!ctx) return __VA_ARGS__
// Commands not allowed between glBegin and glEnd (GL 1.5 §2.6.3).
#define GLC_OUTSIDE_BEGIN_END(...)                    \
  if (ctx->insideBeginEnd()) {                         \
    ctx->recordError(GL_INVALID_OPERATION);            \
    return __VA_ARGS__;                                \
  }                                                    \
  ctx->flushVertices()

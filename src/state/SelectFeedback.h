// src/state/SelectFeedback.h — selection and feedback (GL 1.5 §5.2, §5.3): the render mode's
// buffers, the name stack and the hit being collected, and the PrimitiveSink the rasterizer
// hands primitives to in those modes. Entry points: api_select_feedback.cpp.
#pragma once
#include <GL/gl.h>

#include <cstdint>

#include "raster/PrimitiveSink.h"

namespace gl_compat {

class Context;
struct RasterPosState;

inline constexpr int kMaxNameStackDepth = 64;  // MAX_NAME_STACK_DEPTH, as the reference

struct SelectFeedback final : PrimitiveSink {
  explicit SelectFeedback(Context& c) : ctx(c) {}
  Context& ctx;
  // Selection (§5.2).
  GLuint* selectBuffer = nullptr;
  GLsizei selectSize = 0;
  GLsizei selectCount = 0;  // words written, counting past the end (overflow: > selectSize)
  GLint hits = 0;
  GLuint names[kMaxNameStackDepth] = {};
  int nameDepth = 0;
  bool hitFlag = false;
  float hitMinZ = 1.0f, hitMaxZ = 0.0f;
  // Feedback (§5.3).
  GLfloat* feedbackBuffer = nullptr;
  GLsizei feedbackSize = 0;
  GLenum feedbackType = GL_2D;
  GLsizei feedbackCount = 0;  // values written, counting past the end

  void primitive(int n, const WinVertex* const* v, bool lineReset) override;

  // A vertex reaching the hit test (window z in [0, 1]).
  void hit(float z) {
    hitFlag = true;
    if (z < hitMinZ) hitMinZ = z;
    if (z > hitMaxZ) hitMaxZ = z;
  }
  // Appends the pending hit record, if any, and starts a new one.
  void writeHitRecord();
  void token(float v) {
    if (feedbackBuffer && feedbackCount < feedbackSize) feedbackBuffer[feedbackCount] = v;
    ++feedbackCount;
  }
  // One vertex in the feedback type's layout (table 5.2): window x, y (GL's y up), z, w,
  // RGBA clamped, texture unit 0's (s, t, r, q).
  void vertex(const float* xyzw, const float* rgba, const float* strq);
  // The raster position as a feedback vertex (BITMAP/DRAW_PIXEL/COPY_PIXEL tokens, §5.3).
  void rasterPosToken(GLenum tok, const RasterPosState& r);
};

// The context's selection/feedback state, created on first use.
SelectFeedback& selectFeedbackOf(Context& c);
// glGet of RENDER_MODE, NAME_STACK_DEPTH, MAX_NAME_STACK_DEPTH, SELECTION_BUFFER_SIZE,
// FEEDBACK_BUFFER_SIZE, FEEDBACK_BUFFER_TYPE; false for other names.
bool selectFeedbackQuery(Context& c, GLenum pname, double* out);
// glGetPointerv of SELECTION_BUFFER_POINTER / FEEDBACK_BUFFER_POINTER.
void* selectFeedbackPointer(Context& c, GLenum pname);

}  // namespace gl_compat

// src/state/api_vertex_impl.h — the shared bodies behind the per-type vertex-attribute entry
// points: set the current value, and inside glBegin/glEnd emit a vertex.
#pragma once
#include "state/Context.h"

namespace gl_compat {

// A vertex of the current glBegin/glEnd (ctx.inBeginEnd): the position and the current values
// the batch records. Callers that already hold the context (glArrayElement, glDraw*) call it
// directly rather than fetching the thread-local context again per vertex.
inline void emitVertex(Context& ctx, float x, float y, float z, float w) {
  VertexBatch& b = ctx.batch;
  b.pos.emplace_back(x, y, z, w);
  b.color.push_back(ctx.st.current.color);
  for (int u = 0; u < b.texUnits; ++u) b.tex.push_back(ctx.st.current.texCoord[u]);
  if (b.hasNormals) {
    const float* n = ctx.st.current.normal;
    b.normal.push_back(Vec3f{n[0], n[1], n[2]});
  }
  if (!b.materials.empty()) b.materialOf.push_back(uint16_t(b.materials.size() / 2 - 1));
  // The secondary colour and the fog coordinate per vertex only when a stage reads them (colour
  // sum with lighting off, §3.9; fog from FOG_COORD, §3.10). Neither can change inside
  // glBegin/glEnd, nor between the merged GL_QUADS batches (a change flushes them first).
  const GLState& s = ctx.st;
  if (s.colorSum && !s.light.lighting) b.secondary.push_back(s.current.secondaryColor);
  if (s.fog.enabled && s.fog.coordSrc == GL_FOG_COORD) b.fogCoord.push_back(s.current.fogCoord);
  // Edge flags (§2.6.2) only once one is false: until then every edge is a boundary edge.
  if (!s.current.edgeFlag || !b.edgeFlag.empty()) {
    b.edgeFlag.resize(b.pos.size() - 1, 1);
    b.edgeFlag.push_back(s.current.edgeFlag ? 1 : 0);
  }
}
inline void vertex4f(float x, float y, float z, float w) {
  Context* ctx = Context::current();
  if (!ctx || !ctx->inBeginEnd) return;  // outside glBegin/glEnd a vertex has no effect (§2.6.3)
  emitVertex(*ctx, x, y, z, w);
}
inline void color4f(float r, float g, float b, float a) {
  if (Context* ctx = Context::current()) {
    ctx->st.current.color = Vec4(r, g, b, a);
    // COLOR_MATERIAL: the tracked material terms follow the colour (§2.14.3); the vertex
    // stage lights each vertex with its own colour, so no revalidation is needed.
    if (ctx->st.light.colorMaterial) ctx->st.light.trackColor(ctx->st.current.color);
  }
}
inline void texCoord4f(int unit, float s, float t, float r, float q) {
  if (Context* ctx = Context::current()) ctx->st.current.texCoord[unit] = Vec4(s, t, r, q);
}
// glMultiTexCoord (GL 1.5 §2.7): target is GL_TEXTUREi; any other value is INVALID_ENUM,
// allowed between glBegin and glEnd like every current-value command.
inline void multiTexCoord4f(GLenum target, float s, float t, float r, float q) {
  Context* ctx = Context::current();
  if (!ctx) return;
  if (target < GL_TEXTURE0 || target >= GL_TEXTURE0 + kMaxTextureUnits) return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.current.texCoord[target - GL_TEXTURE0] = Vec4(s, t, r, q);
}
inline void normal3f(float x, float y, float z) {
  if (Context* ctx = Context::current()) {
    ctx->st.current.normal[0] = x;
    ctx->st.current.normal[1] = y;
    ctx->st.current.normal[2] = z;
  }
}
inline void edgeFlag(GLboolean f) {
  if (Context* ctx = Context::current()) ctx->st.current.edgeFlag = f ? GL_TRUE : GL_FALSE;
}
// glRect (§2.9): glBegin(GL_POLYGON) with (x1,y1) (x2,y1) (x2,y2) (x1,y2); an error inside
// glBegin/glEnd.
void rect4f(float x1, float y1, float x2, float y2);

}  // namespace gl_compat

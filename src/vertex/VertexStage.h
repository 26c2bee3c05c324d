// src/vertex/VertexStage.h — per-vertex work: transform, user clip distances, lighting,
// clipping against the view volume, division, viewport, and primitive assembly into
// triangles (with the front/back colour choice of two-sided lighting).
// Receives a validated VertexState and the batch; hands triangles to the rasterizer.
#pragma once
#include <GL/gl.h>

#include <memory>
#include <vector>

#include "raster/LineSetup.h"
#include "raster/PointSetup.h"
#include "raster/Raster.h"
#include "lighting/Lighting.h"
#include "state/Math.h"
#include "texgen/TexGen.h"

namespace gl_compat {

inline constexpr int kMaxTexUnits = 8;  // = kMaxTextureUnits (state/GLState.h)

struct VertexBatch {
  GLenum mode = GL_TRIANGLES;
  std::vector<Vec4> pos;    // object space
  std::vector<Vec4> color;  // current colour at each glVertex
  // Current texture coordinates of units 0..texUnits-1 at each glVertex (vertex i's unit u at
  // tex[i * texUnits + u]). texUnits is the highest unit with a texture target enabled, plus
  // one, when glBegin is called: a draw without texturing records none.
  int texUnits = 0;
  std::vector<Vec4> tex;
  // The current normal at each glVertex, recorded only when hasNormals: glBegin sets it when
  // lighting is on or a texgen mode of a unit in use needs eye normals (Context::beginBatch).
  bool hasNormals = false;
  std::vector<Vec3f> normal;
  // glMaterial between glBegin and glEnd (GL 1.5 §2.14.2: it applies from the next vertex on,
  // as the reference applies it, probed): the front and back materials in force, as snapshots
  // (materials[2k] front, [2k+1] back), and each vertex's snapshot k. Both empty when no
  // glMaterial came inside this glBegin/glEnd: the validated state serves every vertex.
  std::vector<MaterialState> materials;
  std::vector<uint16_t> materialOf;
  // Drawn by glDrawElements & co: the reference turns indexed GL_QUADS into the triangles
  // (v0, v1, v3), (v1, v2, v3) before its draw module (probed: the v1–v3 split even unclipped,
  // while DrawArrays and immediate mode split along v0–v2; other modes are unaffected).
  bool indexed = false;
  // The current secondary colour and fog coordinate at each glVertex, recorded only when the
  // colour sum (lighting off) or FOG_COORD fog reads them (api_vertex_impl.h); a vertex without
  // one takes VertexState::secondary / fogCoord.
  std::vector<Vec4> secondary;
  std::vector<float> fogCoord;
  // The edge flag at each glVertex (GL 1.5 §2.6.2), recorded only once some vertex of the batch
  // has it false (earlier vertices then read true); empty: every flag is true.
  std::vector<uint8_t> edgeFlag;
  void clear() {
    indexed = false;
    edgeFlag.clear();
    secondary.clear();
    fogCoord.clear();
    pos.clear();
    color.clear();
    tex.clear();
    normal.clear();
    materials.clear();
    materialOf.clear();
  }
};

struct VertexState {
  Mat4 mvp{1.0f};        // projection * modelview, multiplied in float as the reference does
  Mat4 modelview{1.0f};  // for eye coordinates (user clip planes)
  Vec4 userPlane[8]{};   // eye space, enabled planes only (MAX_CLIP_PLANES 8)
  int numUserPlanes = 0;
  float vpScale[3] = {1, 1, 1}, vpOffset[3] = {0, 0, 0};  // window = ndc * scale + offset
  // llvmpipe profile: the reference's vertex arithmetic. Clip coordinates unfused (as in the
  // exact profile), window = fma(ndc, scale, offset) for the vertices the
  // clipper did not make (the reference's vertex shader; its C clipper leaves the ones it
  // makes unfused), and y down: validate() flips the y scale and offset, and the raster key's
  // llvmpipeNumerics reads y that way (raster/Raster.h).
  bool llvmpipeArithmetic = false;
  bool flat = false;
  // Texture units whose coordinates reach the rasterizer (= RasterKey::texUnits), and each
  // one's texture matrix (GL 1.5 §2.10.2), skipped when it is the identity.
  uint8_t texUnits = 0;
  uint8_t texMatrixIdentity = 0xFF;  // bit u: unit u's matrix is the identity
  Mat4 texMatrix[kMaxTexUnits];
  // Texture coordinate generation (texgen/TexGen.h), applied before the texture matrix
  // (SPEC_NOTES 1). texGenUnits: units of texUnits that generate some coordinate; the eye
  // position and eye normal are computed per vertex only when needEye / needNormal.
  uint8_t texGenUnits = 0;
  bool needEye = false, needNormal = false;
  TexGenUnit texGen[kMaxTexUnits];
  NormalTransform normalTransform;
  // Lighting (lighting/Lighting.h): the lit colours replace the vertex colour before clipping
  // (GL 1.5 §2.14). With twoSide each vertex also carries its back colour, and each triangle
  // after clipping takes the colours of the face it shows, decided as the reference decides it:
  // llvmpipe's setup, on the snapped window coordinates, with the sign culling uses (so the
  // choice and culling always agree).
  bool lighting = false;
  LightingSetup light;
  // Per-vertex materials (VertexBatch::materials): one setup per snapshot, set by
  // Context::draw for the one draw that needs them, else null.
  const LightingSetup* materialSetups = nullptr;
  const uint16_t* materialOf = nullptr;
  // Colour sum (GL 1.5 §3.9): the vertices carry a secondary colour (RasterKey::colorSum) — the
  // separate specular colour when lit, else the current secondary colour (a vertex the batch
  // recorded none for takes `secondary`, the current value when the draw was validated).
  bool colorSum = false;
  Vec4 secondary{0, 0, 0, 1};
  // Fog (§3.10): the vertices carry a fog coordinate (RasterKey::fog): |z_eye| (FRAGMENT_DEPTH,
  // Mesa's plane distance, SPEC_NOTES 2) or the current fog coordinate (FOG_COORD; `fogCoord`
  // for a vertex the batch recorded none for).
  bool fog = false, fogFromDepth = true;
  float fogCoord = 0.0f;
  // Lines and points (GL 1.5 §3.3-3.4; the reference's rules: raster/LineSetup.h,
  // raster/PointSetup.h), validated from state/LinePointState.h.
  LineParams line;
  PointParams point;
  // glPolygonMode (§3.5.4) other than FILL for some face: polygons go through the reference's
  // unfilled stage (VertexStage.cpp unfilled*): their own decomposition with edge flags, culling
  // and the two-sided colour choice per triangle in float, polygon offset of LINE and POINT
  // (lines_points_findings.md §7). FILL faces of such a draw are filled triangles.
  struct Unfilled {
    bool active = false;
    GLenum mode[2] = {GL_FILL, GL_FILL};  // front, back
    bool offsetLine = false, offsetPoint = false;
    float factor = 0.0f, units = 0.0f;
  } unfilled;
};

// Per-vertex storage a caller keeps between draws (VertexStage.cpp), so that a draw does not
// allocate it afresh; null: drawBatch uses storage of its own for this draw.
struct VertexScratch;
std::shared_ptr<VertexScratch> makeVertexScratch();

void drawBatch(const VertexState& vs, const RasterState& rs, const VertexBatch& batch,
               VertexScratch* scratch = nullptr);

}  // namespace gl_compat

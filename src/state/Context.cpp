// src/state/Context.cpp — context lifetime, the current-context pointer (the one piece of
// mutable global state, thread-local), validation of state into a draw description.
#include "state/Context.h"
#include "state/SelectFeedback.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>
#include <string>

namespace gl_compat {
namespace {
// initial-exec: every vertex command reads it (glColor, glVertex: several reads per vertex), and
// the general-dynamic model a shared library gets by default made each read a __tls_get_addr
// call (6.5 % of list_bench's immediate-mode instructions). Mesa's own current-context pointer
// is initial-exec for the same reason.
[[gnu::tls_model("initial-exec")]] thread_local Context* tCurrent = nullptr;

DepthFunc depthFuncFromGL(GLenum f) {
  switch (f) {
    case GL_NEVER: return DepthFunc::Never;
    case GL_LESS: return DepthFunc::Less;
    case GL_EQUAL: return DepthFunc::Equal;
    case GL_LEQUAL: return DepthFunc::LEqual;
    case GL_GREATER: return DepthFunc::Greater;
    case GL_NOTEQUAL: return DepthFunc::NotEqual;
    case GL_GEQUAL: return DepthFunc::GEqual;
    default: return DepthFunc::Always;
  }
}

// The stages after texturing (GL 1.5 §3.9–4.1.10): their key bits and uniforms. A stage whose
// effect is the identity is left out (stencil without a stencil buffer passes and writes
// nothing, §4.1.5; logic op COPY; blending ONE, ZERO with FUNC_ADD).
uint8_t validateFragmentOps(const GLState& st, const Framebuffer& fb, bool colorSum, bool fog,
                            FragmentUniforms& u) {
  uint8_t ops = 0;
  if (colorSum) ops |= FragOp::kColorSum;
  if (fog) {
    ops |= FragOp::kFog;
    const FogState& f = st.fog;
    u.fogMode = f.mode == GL_LINEAR ? 0 : f.mode == GL_EXP ? 1 : 2;
    u.fogStart = f.start;
    u.fogEnd = f.end;
    u.fogDensity = f.density;
    // Mesa's STATE_FOG_PARAMS_OPTIMIZED (SPEC_NOTES 2; prog_statevars.c).
    u.linScale = f.end == f.start ? 1.0f : float(-1.0f / (f.end - f.start));
    u.linBias = f.end * -u.linScale;
    u.expScale = float(double(f.density) * 1.4426950408889634);   // log2(e)
    u.exp2Scale = float(double(f.density) * 1.2011224087864498);  // 1/sqrt(ln 2)
    for (int c = 0; c < 4; ++c) u.fogColor[c] = f.color[c];
  }
  if (st.alphaTest && st.alphaFunc != GL_ALWAYS) {
    ops |= FragOp::kAlphaTest;
    u.alphaFunc = depthFuncFromGL(st.alphaFunc);
    u.alphaRef = st.alphaRef;
    u.alphaRef8 = std::nearbyint(st.alphaRef * 255.0f);
  }
  if (st.stencil.enabled && fb.stencilBits > 0) {
    ops |= FragOp::kStencil;
    const StencilState& t = st.stencil;
    u.stencilFunc = depthFuncFromGL(t.func);
    u.stencilRef = uint8_t(std::clamp(t.ref, 0, 255));
    u.stencilValueMask = uint8_t(t.valueMask & 0xffu);
    u.stencilWriteMask = uint8_t(t.writeMask & 0xffu);
    u.stencilFail = t.fail;
    u.stencilZFail = t.zfail;
    u.stencilZPass = t.zpass;
  }
  if (st.colorLogicOp) {
    if (st.logicOp != GL_COPY) {
      ops |= FragOp::kLogicOp;
      u.logicOp = st.logicOp;
    }
  } else if (st.blend.enabled) {
    const BlendState& b = st.blend;
    const bool identity = b.equation == GL_FUNC_ADD && b.srcRGB == GL_ONE && b.srcA == GL_ONE &&
                          b.dstRGB == GL_ZERO && b.dstA == GL_ZERO;
    if (!identity) {
      ops |= FragOp::kBlend;
      u.srcRGB = b.srcRGB;
      u.dstRGB = b.dstRGB;
      u.srcA = b.srcA;
      u.dstA = b.dstA;
      u.equation = b.equation;
      for (int c = 0; c < 4; ++c) {
        u.blendColor[c] = b.color[c];
        u.blendColor8[c] = uint8_t(std::nearbyint(b.color[c] * 255.0f));  // SPEC_NOTES 0
      }
    }
  }
  return ops;
}

}  // namespace

Context::Context(int depthBits, int stencilBits, int accumBits, GLenum format)
    : osmesaFormat(format) {
  fb.configure(depthBits, stencilBits, accumBits);
  const char* prof = std::getenv("GL_COMPAT_PROFILE");
  if (prof && std::strcmp(prof, "llvmpipe") == 0) profile = GL_COMPAT_PROFILE_LLVMPIPE;
  const char* gen = std::getenv("GL_COMPAT_GENERIC");
  forceGeneric = gen && std::strcmp(gen, "0") != 0 && gen[0] != '\0';
  // GL_COMPAT_THREADS: more than one thread rasterizes through tiles (raster/TileBinner.h);
  // its threads start at the first large draw and are joined when the context is destroyed.
  if (const unsigned threads = rasterThreadsFromEnv(); threads > 1)
    rasterState.binner = std::make_unique<TileBinner>(threads);
}

Context* Context::current() { return tCurrent; }
void Context::setCurrent(Context* c) { tCurrent = c; }

void recordCurrentError(unsigned int error) {
  if (Context* c = Context::current()) c->recordError(GLenum(error));
}

void reportMissingOnce(const char* what) {
  static std::mutex m;
  static std::set<std::string> seen;
  std::lock_guard<std::mutex> lock(m);
  if (seen.insert(what).second) std::fprintf(stderr, "gl_compat: %s is not implemented\n", what);
}

void Context::validate() {
  if (!dirty) return;
  VertexState& vs = vertexState;
  vs.modelview = st.modelview.top();
  vs.mvp = st.projection.top() * st.modelview.top();
  vs.numUserPlanes = 0;
  for (int p = 0; p < kMaxClipPlanes; ++p)
    if (st.clipPlaneEnabled & (1u << p)) vs.userPlane[vs.numUserPlanes++] = st.clipPlane[p];
  // Viewport transform (§2.11.1): window = ndc * scale + offset, in float like the reference.
  const bool llvmpipe = profile == GL_COMPAT_PROFILE_LLVMPIPE;
  const float w = float(st.viewport[2]), h = float(st.viewport[3]);
  vs.vpScale[0] = w * 0.5f;
  vs.vpOffset[0] = float(st.viewport[0]) + w * 0.5f;
  vs.vpScale[1] = h * 0.5f;
  vs.vpOffset[1] = float(st.viewport[1]) + h * 0.5f;
  if (llvmpipe) {
    // The reference rasterizes OSMesa's buffer y down: st/mesa negates the y scale and takes
    // the offset from the framebuffer height (st_atom_viewport.c), and the draw module applies
    // it with a fused multiply-add to the vertices it did not clip (measured: Rasterizer.cpp).
    vs.vpScale[1] = -vs.vpScale[1];
    vs.vpOffset[1] = float(fb.height) - vs.vpOffset[1];
  }
  vs.llvmpipeArithmetic = llvmpipe;
  const float n = float(st.depthRange[0]), f = float(st.depthRange[1]);
  vs.vpScale[2] = (f - n) * 0.5f;
  vs.vpOffset[2] = (n + f) * 0.5f;
  vs.flat = st.shadeModel == GL_FLAT;
  buildLinePointParams(st, vs, rasterState);  // api_lines_points.cpp

  RasterState& rs = rasterState;
  RasterKey key{};
  const bool depthOn = st.depthTest && fb.depthBits > 0;
  key.depthFunc = depthOn ? depthFuncFromGL(st.depthFunc) : DepthFunc::Off;
  key.depthWrite = depthOn && st.depthMask;
  key.depth16 = fb.depthBits == 16;
  key.smooth = !vs.flat;
  key.perspective = true;
  key.colorWrite = st.drawBuffer == GL_NONE
                       ? 0
                       : uint8_t((st.colorMask[0] ? 1 : 0) | (st.colorMask[1] ? 2 : 0) |
                                 (st.colorMask[2] ? 4 : 0) | (st.colorMask[3] ? 8 : 0));
  key.llvmpipeNumerics = llvmpipe;
  key.texUnits = validateTextures(llvmpipe);
  vs.texUnits = key.texUnits;
  vs.texMatrixIdentity = 0;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    vs.texMatrix[u] = st.texture[u].top();
    if (vs.texMatrix[u] == Mat4(1.0f)) vs.texMatrixIdentity |= uint8_t(1u << u);
  }
  // Texgen (§2.10.4) on the units that texture the draw; eye position and normal only when
  // a generated coordinate needs them (issue 4 "skip what a scene doesn't need").
  vs.texGenUnits = 0;
  vs.needEye = vs.needNormal = false;
  for (unsigned m = vs.texUnits; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    const TexGenUnitState& g = st.tex.units[u].texGen;
    if (!(g.enabled & 0xFu)) continue;
    vs.texGen[u] = buildTexGenUnit(g);
    vs.texGenUnits |= uint8_t(1u << u);
    vs.needEye |= vs.texGen[u].needsEye();
    vs.needNormal |= vs.texGen[u].needsNormal();
  }
  // GL_FEEDBACK reports unit 0's coordinates (§5.3); from a unit that does not texture, as
  // given (probed: neither texgen nor the texture matrix applies).
  if (feedbackTexCoords && !(vs.texUnits & 1u)) {
    vs.texUnits |= 1u;
    vs.texMatrixIdentity |= 1u;
  }
  // Lighting (§2.14, lighting/Lighting.h): off costs nothing past this flag.
  vs.lighting = st.light.lighting != GL_FALSE;
  if (vs.lighting) {
    vs.light = buildLighting(st.light, llvmpipe);
    vs.needEye |= vs.light.needEye;
    vs.needNormal = true;
  }
  // Colour sum (GL 1.5 §3.9): always applied when lighting is on (the secondary colour is the
  // separate specular colour, or zero: then the sum changes nothing and is skipped), else when
  // COLOR_SUM is enabled.
  vs.colorSum = vs.lighting ? vs.light.separateSpecular : st.colorSum != GL_FALSE;
  // Fog (§3.10).
  vs.fog = st.fog.enabled != GL_FALSE;
  vs.fogFromDepth = st.fog.coordSrc != GL_FOG_COORD;
  key.fragOps = validateFragmentOps(st, fb, vs.colorSum, vs.fog, rasterState.frag);
  if (vs.needNormal) vs.normalTransform = buildNormalTransform(vs.modelview, st.normalize, st.rescaleNormal);
  rs.key = key;
  rs.fb = &fb;
  rs.rect[0] = 0;
  rs.rect[1] = 0;
  rs.rect[2] = fb.width;
  rs.rect[3] = fb.height;
  if (st.scissorTest) {  // §4.1.2, folded into the rectangle the rasterizer visits
    rs.rect[0] = std::max(rs.rect[0], st.scissor[0]);
    rs.rect[1] = std::max(rs.rect[1], st.scissor[1]);
    rs.rect[2] = std::min<long long>(rs.rect[2], (long long)st.scissor[0] + st.scissor[2]);
    rs.rect[3] = std::min<long long>(rs.rect[3], (long long)st.scissor[1] + st.scissor[3]);
  }
  rs.cullFront = st.cullFaceEnabled && (st.cullFace == GL_FRONT || st.cullFace == GL_FRONT_AND_BACK);
  rs.cullBack = st.cullFaceEnabled && (st.cullFace == GL_BACK || st.cullFace == GL_FRONT_AND_BACK);
  rs.frontIsCCW = st.frontFace == GL_CCW;
  rs.forceGeneric = forceGeneric;
  rs.countSamples = st.activeQuery != 0;
  rs.sink = renderMode == GL_RENDER ? nullptr : static_cast<PrimitiveSink*>(&selectFeedbackOf(*this));
  rs.stats = &stats;
  dirty = 0;
}

// Texture units (GL 1.5 §3.8.15–3.8.16): for each unit its enabled target of highest priority
// (cube map > 3D > 2D > 1D) whose object is complete — an incomplete one passes to the next
// enabled target, as the reference does (probed: an incomplete cube map with a complete 2D
// texture enabled samples the 2D texture) — and then each usable unit's environment program for
// the texture's base format. Returns the mask of units that texture the draw.
uint8_t Context::validateTextures(bool llvmpipe) {
  TextureUniforms& tu = rasterState.tex;
  uint8_t usable = 0;
  static constexpr int kPriority[] = {kTexCube, kTex3D, kTex2D, kTex1D};
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnitState& unit = st.tex.units[u];
    if (!unit.enabled) continue;
    for (const int target : kPriority) {
      if (!((unit.enabled >> target) & 1u)) continue;
      // The reference rasterizes y down in the llvmpipe profile (raster/Raster.h), which decides
      // the quad's derivative lanes (texture/SamplerView.h).
      if (buildSamplerView(*unit.bound[target], unit.env.lodBias, llvmpipe, llvmpipe, &tu.view[u])) {
        usable |= uint8_t(1u << u);
        break;
      }
    }
  }
  for (unsigned m = usable; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    tu.env[u] = buildEnvProgram(st.tex.units[u].env, tu.view[u].baseFormat, u, usable);
  }
  return usable;
}

void Context::flushBatch() {
  if (batch.mode == GL_QUADS && batch.materials.empty()) {
    // Mesa merges a quads draw only onto one whose vertex count is a multiple of four.
    // (A batch with glMaterial inside is drawn on its own: its per-vertex materials.)
    if (pending.pos.size() % 4 != 0 ||
        (!pending.pos.empty() && (pending.texUnits != batch.texUnits || pending.hasNormals != batch.hasNormals ||
                                  pending.indexed != batch.indexed)))
      drawPending();
    pending.mode = GL_QUADS;
    pending.indexed = batch.indexed;
    pending.texUnits = batch.texUnits;
    pending.hasNormals = batch.hasNormals;
    pending.normal.insert(pending.normal.end(), batch.normal.begin(), batch.normal.end());
    if (!batch.edgeFlag.empty() || !pending.edgeFlag.empty()) {  // keep one flag per vertex
      pending.edgeFlag.resize(pending.pos.size(), 1);
      pending.edgeFlag.insert(pending.edgeFlag.end(), batch.edgeFlag.begin(), batch.edgeFlag.end());
      pending.edgeFlag.resize(pending.pos.size() + batch.pos.size(), 1);
    }
    pending.pos.insert(pending.pos.end(), batch.pos.begin(), batch.pos.end());
    pending.color.insert(pending.color.end(), batch.color.begin(), batch.color.end());
    pending.tex.insert(pending.tex.end(), batch.tex.begin(), batch.tex.end());
    pending.secondary.insert(pending.secondary.end(), batch.secondary.begin(), batch.secondary.end());
    pending.fogCoord.insert(pending.fogCoord.end(), batch.fogCoord.begin(), batch.fogCoord.end());
    return;
  }
  flushVertices();
  draw(batch);
}

void Context::drawPending() {
  draw(pending);
  pending.clear();
}

void Context::draw(const VertexBatch& b) {
  validate();
  // Current values the batch did not record per vertex (VertexBatch::secondary, fogCoord).
  vertexState.secondary = st.current.secondaryColor;
  vertexState.fogCoord = st.current.fogCoord;
  currentTriangleHook(&rasterState.hook, &rasterState.hookUser);
  // A polygon-stippled draw's filled triangles take the generic core (FragOp::kStipple).
  if (rasterRunsGeneric(rasterState.key, rasterState.forceGeneric) || rasterState.polygonStipple)
    ++stats.genericPathDraws;
  if (rasterState.key.llvmpipeNumerics) ++stats.llvmpipeDraws;
  if (vertexState.lighting && !b.materials.empty()) {
    // glMaterial between glBegin and glEnd: one lighting setup per material snapshot.
    std::vector<LightingSetup> setups(b.materials.size() / 2);
    LightingState ls = st.light;
    for (size_t k = 0; k < setups.size(); ++k) {
      ls.material[0] = b.materials[2 * k];
      ls.material[1] = b.materials[2 * k + 1];
      setups[k] = buildLighting(ls, profile == GL_COMPAT_PROFILE_LLVMPIPE);
    }
    vertexState.materialSetups = setups.data();
    vertexState.materialOf = b.materialOf.data();
    drawBatch(vertexState, rasterState, b, vertexScratch.get());
    vertexState.materialSetups = nullptr;
    vertexState.materialOf = nullptr;
    return;
  }
  drawBatch(vertexState, rasterState, b, vertexScratch.get());
}

}  // namespace gl_compat

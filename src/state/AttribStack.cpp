// src/state/AttribStack.cpp — the save and restore of each attribute group (AttribStack.h), and
// the entry points glPushAttrib / glPopAttrib (GL 1.5 §6.1.14): depth MAX_ATTRIB_STACK_DEPTH
// (16, the reference's), STACK_OVERFLOW / STACK_UNDERFLOW leaving the stack as it was, and
// INVALID_OPERATION between glBegin and glEnd.
#include "state/AttribStack.h"

#include <algorithm>
#include <memory>

#include "state/Context.h"
#include "state/StateQueries.h"
#include "state/dlist/ListBuilder.h"

namespace gl_compat {

namespace {

// The boolean enables of ENABLE_BIT held in capabilityFlag (api_state.cpp), in a fixed order.
constexpr GLenum kEnableCaps[] = {GL_DEPTH_TEST, GL_SCISSOR_TEST, GL_CULL_FACE, GL_DITHER, GL_NORMALIZE,
                                  GL_RESCALE_NORMAL, GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE,
                                  GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_POINT_SMOOTH, GL_LINE_SMOOTH,
                                  GL_POLYGON_SMOOTH, GL_LIGHTING, GL_COLOR_MATERIAL, GL_LIGHT0, GL_LIGHT1,
                                  GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7,
                                  GL_FOG, GL_COLOR_SUM, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_BLEND,
                                  GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP};
static_assert(std::size(kEnableCaps) <= std::tuple_size<decltype(AttribSnapshot::enables)>::value);

GLenum* hintSlot(GLState& s, int i) {
  GLenum* h[7] = {&s.hintPerspective, &s.hintPointSmooth, &s.hintLineSmooth, &s.hintPolygonSmooth,
                  &s.hintFog, &s.hintGenerateMipmap, &s.hintTextureCompression};
  return h[i];
}

GLboolean* multisampleSlot(GLState& s, int i) {
  GLboolean* m[5] = {&s.multisample, &s.sampleAlphaToCoverage, &s.sampleAlphaToOne, &s.sampleCoverage,
                     &s.sampleCoverageInvert};
  return m[i];
}

// The object a saved binding names. A name deleted since the push is bound again, which (as a
// first bind does, §3.8.12) makes a new object of the target: the reference's pop rebinds by
// name (probed: glIsTexture is true again after glPopAttrib, the saved parameters applied).
TextureObject* objectNamed(TextureState& t, int target, GLuint name) {
  if (name == 0) return &t.defaults[target];
  if (auto it = t.objects.find(name); it != t.objects.end()) return it->second.get();
  auto made = std::make_unique<TextureObject>();
  made->name = name;
  made->setTarget(TexTarget(target));
  TextureObject* obj = made.get();
  t.objects[name] = std::move(made);
  t.generated.erase(name);
  t.maxName = std::max(t.maxName, name);
  return obj;
}

}  // namespace

namespace {

// One direction of a copy between the state and a snapshot: save copies state → snapshot,
// restore snapshot → state. saveAttribs and restoreAttribs share every group's field list
// (groupFields), so the two can never disagree on what a group holds.
struct Mover {
  bool save;
  template <class T>
  void operator()(T& state, T& snap) const {
    if (save) snap = state;
    else state = snap;
  }
  template <class T, size_t N>
  void operator()(T (&state)[N], T (&snap)[N]) const {
    for (size_t i = 0; i < N; ++i) (*this)(state[i], snap[i]);
  }
};

// The groups of `mask` that live in plain fields (the texture group, which resolves names, is
// handled by saveAttribs / restoreAttribs themselves).
void groupFields(Context& c, GLbitfield mask, AttribSnapshot& snap, Mover mv) {
  GLState& s = c.st;
  if (mask & GL_CURRENT_BIT) {
    mv(s.current, snap.current);
    mv(c.rasterPos, snap.rasterPos);  // the raster position is current state (table 6.6)
  }
  if (mask & GL_ACCUM_BUFFER_BIT) mv(c.accum.clearValue, snap.accumClear);
  if (mask & GL_LIST_BIT) mv(listsOf(c).base, snap.listBase);
  if (mask & GL_EVAL_BIT) {
    if (mv.save) snap.eval = saveEvalAttribs(c);
    else restoreEvalAttribs(c, snap.eval);
  }
  if (mask & GL_ENABLE_BIT) {
    uint32_t dirty;
    for (size_t i = 0; i < std::size(kEnableCaps); ++i) mv(*capabilityFlag(c, kEnableCaps[i], &dirty), snap.enables[i]);
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      mv(s.tex.units[size_t(u)].enabled, snap.texEnabled[size_t(u)]);
      mv(s.tex.units[size_t(u)].texGen.enabled, snap.texGenEnabled[size_t(u)]);
    }
    // The MAP1_*/MAP2_* and AUTO_NORMAL enables are "eval/enable" state (§6.1.14 table 6.31):
    // ENABLE_BIT holds them too. They share snap.eval with EVAL_BIT; when both groups are
    // pushed, both copy the same values.
    EvalAttribs& ev = evalState(c).a;
    mv(ev.map1Enabled, snap.eval.map1Enabled);
    mv(ev.map2Enabled, snap.eval.map2Enabled);
    mv(ev.autoNormal, snap.eval.autoNormal);
  }
  if (mask & (GL_ENABLE_BIT | GL_TRANSFORM_BIT)) mv(s.clipPlaneEnabled, snap.clipPlaneEnabled);
  if (mask & GL_TRANSFORM_BIT) {
    mv(s.matrixMode, snap.matrixMode);
    mv(s.clipPlane, snap.clipPlane);
    mv(s.normalize, snap.normalize);
    mv(s.rescaleNormal, snap.rescaleNormal);
  }
  if (mask & GL_VIEWPORT_BIT) {
    mv(s.viewport, snap.viewport);
    mv(s.depthRange, snap.depthRange);
  }
  if (mask & GL_POLYGON_BIT) {
    mv(s.cullFaceEnabled, snap.cullFaceEnabled);
    mv(s.polygonSmooth, snap.polygonSmooth);
    mv(s.cullFace, snap.cullFace);
    mv(s.frontFace, snap.frontFace);
    mv(s.polygonMode, snap.polygonMode);
  }
  if (mask & GL_SCISSOR_BIT) {
    mv(s.scissorTest, snap.scissorTest);
    mv(s.scissor, snap.scissor);
  }
  if (mask & GL_DEPTH_BUFFER_BIT) {
    mv(s.depthTest, snap.depthTest);
    mv(s.depthMask, snap.depthMask);
    mv(s.depthFunc, snap.depthFunc);
    mv(s.clearDepth, snap.clearDepth);
  }
  if (mask & GL_COLOR_BUFFER_BIT) {
    mv(s.colorMask, snap.colorMask);
    mv(s.clearColor, snap.clearColor);
    mv(s.drawBuffer, snap.drawBuffer);
    mv(s.dither, snap.dither);
    // Alpha test, blending and logic op with their enables (§6.1.14 table 6.17).
    mv(s.alphaTest, snap.alphaTest);
    mv(s.alphaFunc, snap.alphaFunc);
    mv(s.alphaRef, snap.alphaRef);
    mv(s.blend, snap.blend);
    mv(s.colorLogicOp, snap.colorLogicOp);
    mv(s.indexLogicOp, snap.indexLogicOp);
    mv(s.logicOp, snap.logicOp);
  }
  if (mask & GL_STENCIL_BUFFER_BIT) {
    mv(s.clearStencil, snap.clearStencil);
    mv(s.stencil, snap.stencil);  // with STENCIL_TEST
  }
  if (mask & GL_FOG_BIT) {
    mv(s.fog, snap.fog);  // with the FOG enable
    mv(s.colorSum, snap.colorSum);  // COLOR_SUM is fog/enable state (also in kEnableCaps)
  }
  if (mask & GL_LINE_BIT) mv(s.lineSmooth, snap.lineSmooth);
  if (mask & GL_POINT_BIT) mv(s.pointSmooth, snap.pointSmooth);
  moveLinePointAttribs(s.lp, snap.lp, mask, mv);  // state/LinePointState.h
  if (mask & GL_HINT_BIT)
    for (int i = 0; i < 7; ++i) mv(*hintSlot(s, i), snap.hints[i]);
  if (mask & GL_LIGHTING_BIT) {
    mv(s.light, snap.light);
    mv(s.shadeModel, snap.shadeModel);
  }
  if (mask & GL_PIXEL_MODE_BIT) {
    mv(s.readBuffer, snap.readBuffer);
    mv(s.tex.transfer, snap.transfer);
    mv(s.pixelMode, snap.pixelMode);
  }
  if (mask & GL_MULTISAMPLE_BIT) {
    for (int i = 0; i < 5; ++i) mv(*multisampleSlot(s, i), snap.multisample[i]);
    mv(s.sampleCoverageValue, snap.sampleCoverageValue);
  }
  if (mask & GL_TEXTURE_BIT) {
    mv(s.activeTexture, snap.activeTexture);
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      TextureUnitState& unit = s.tex.units[size_t(u)];
      TextureUnitSnapshot& o = snap.units[size_t(u)];
      mv(unit.enabled, o.enabled);
      mv(unit.env, o.env);
      mv(unit.texGen, o.texGen);
    }
  }
}

}  // namespace

void saveAttribs(Context& c, GLbitfield mask, AttribSnapshot& out) {
  out.mask = mask;
  groupFields(c, mask, out, Mover{true});
  if (mask & GL_TEXTURE_BIT) {
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      const TextureUnitState& unit = c.st.tex.units[size_t(u)];
      TextureUnitSnapshot& o = out.units[size_t(u)];
      for (int t = 0; t < kTexTargetCount; ++t) {
        o.bound[t] = unit.bound[t]->name;
        o.sampler[t] = unit.bound[t]->sampler;
        o.priority[t] = unit.bound[t]->priority;
      }
    }
  }
}

void restoreAttribs(Context& c, const AttribSnapshot& in) {
  AttribSnapshot snap = in;  // groupFields moves through a mutable snapshot
  groupFields(c, in.mask, snap, Mover{false});
  GLState& s = c.st;
  if (in.mask & GL_TEXTURE_BIT) {
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      TextureUnitState& unit = s.tex.units[size_t(u)];
      const TextureUnitSnapshot& o = in.units[size_t(u)];
      for (int t = 0; t < kTexTargetCount; ++t) {
        TextureObject* obj = objectNamed(s.tex, t, o.bound[t]);
        if (obj->target != t) {  // the name was reused for another target meanwhile
          unit.bound[t] = &s.tex.defaults[t];
          continue;
        }
        unit.bound[t] = obj;
        obj->sampler = o.sampler[t];
        obj->priority = o.priority[t];
      }
    }
  }
  c.markDirty(kDirtyAll);
}

}  // namespace gl_compat

using namespace gl_compat;

extern "C" {

GLAPI void GLAPIENTRY glPushAttrib(GLbitfield mask) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (ctx->st.attribStack.size() >= size_t(kMaxAttribDepth)) return ctx->recordError(GL_STACK_OVERFLOW);
  auto snap = std::make_shared<AttribSnapshot>();
  saveAttribs(*ctx, mask, *snap);
  ctx->st.attribStack.push_back(std::move(snap));
}

GLAPI void GLAPIENTRY glPopAttrib(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (ctx->st.attribStack.empty()) return ctx->recordError(GL_STACK_UNDERFLOW);
  const std::shared_ptr<AttribSnapshot> snap = ctx->st.attribStack.back();
  ctx->st.attribStack.pop_back();
  restoreAttribs(*ctx, *snap);
}

}  // extern "C"

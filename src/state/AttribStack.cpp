// src/state/AttribStack.cpp — the save and restore of each attribute group (AttribStack.h), and
// the entry points glPushAttrib / glPopAttrib (GL 1.5 §6.1.14): depth MAX_ATTRIB_STACK_DEPTH
// (16, the reference's), STACK_OVERFLOW / STACK_UNDERFLOW leaving the stack as it was, and
// INVALID_OPERATION between glBegin and glEnd.
#include "state/AttribStack.h"

#include <algorithm>
#include <memory>

#include "state/Context.h"
#include "state/StateQueries.h"

namespace gl_compat {

namespace {

// The boolean enables of ENABLE_BIT held in capabilityFlag (api_state.cpp), in a fixed order.
constexpr GLenum kEnableCaps[] = {GL_DEPTH_TEST, GL_SCISSOR_TEST, GL_CULL_FACE, GL_DITHER, GL_NORMALIZE,
                                  GL_RESCALE_NORMAL, GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE,
                                  GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_POINT_SMOOTH, GL_LINE_SMOOTH,
                                  GL_POLYGON_SMOOTH, GL_LIGHTING, GL_COLOR_MATERIAL, GL_LIGHT0, GL_LIGHT1,
                                  GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7};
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

void saveAttribs(Context& c, GLbitfield mask, AttribSnapshot& out) {
  GLState& s = c.st;
  out.mask = mask;
  if (mask & GL_CURRENT_BIT) out.current = s.current;
  if (mask & GL_ENABLE_BIT) {
    uint32_t dirty;
    for (size_t i = 0; i < std::size(kEnableCaps); ++i) out.enables[i] = *capabilityFlag(c, kEnableCaps[i], &dirty);
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      out.texEnabled[size_t(u)] = s.tex.units[size_t(u)].enabled;
      out.texGenEnabled[size_t(u)] = s.tex.units[size_t(u)].texGen.enabled;
    }
  }
  if (mask & (GL_ENABLE_BIT | GL_TRANSFORM_BIT)) out.clipPlaneEnabled = s.clipPlaneEnabled;
  if (mask & GL_TRANSFORM_BIT) {
    out.matrixMode = s.matrixMode;
    std::copy(s.clipPlane, s.clipPlane + kMaxClipPlanes, out.clipPlane);
    out.normalize = s.normalize, out.rescaleNormal = s.rescaleNormal;
  }
  if (mask & GL_VIEWPORT_BIT) {
    std::copy(s.viewport, s.viewport + 4, out.viewport);
    std::copy(s.depthRange, s.depthRange + 2, out.depthRange);
  }
  if (mask & GL_POLYGON_BIT) {
    out.cullFaceEnabled = s.cullFaceEnabled, out.polygonSmooth = s.polygonSmooth;
    out.cullFace = s.cullFace, out.frontFace = s.frontFace;
    out.polygonMode[0] = s.polygonMode[0], out.polygonMode[1] = s.polygonMode[1];
  }
  if (mask & GL_SCISSOR_BIT) {
    out.scissorTest = s.scissorTest;
    std::copy(s.scissor, s.scissor + 4, out.scissor);
  }
  if (mask & GL_DEPTH_BUFFER_BIT) {
    out.depthTest = s.depthTest, out.depthMask = s.depthMask, out.depthFunc = s.depthFunc;
    out.clearDepth = s.clearDepth;
  }
  if (mask & GL_COLOR_BUFFER_BIT) {
    std::copy(s.colorMask, s.colorMask + 4, out.colorMask);
    std::copy(s.clearColor, s.clearColor + 4, out.clearColor);
    out.drawBuffer = s.drawBuffer, out.dither = s.dither;
  }
  if (mask & GL_STENCIL_BUFFER_BIT) out.clearStencil = s.clearStencil;
  if (mask & GL_LINE_BIT) out.lineSmooth = s.lineSmooth;
  if (mask & GL_POINT_BIT) out.pointSmooth = s.pointSmooth;
  if (mask & GL_HINT_BIT)
    for (int i = 0; i < 7; ++i) out.hints[i] = *hintSlot(s, i);
  if (mask & GL_LIGHTING_BIT) out.light = s.light, out.shadeModel = s.shadeModel;
  if (mask & GL_PIXEL_MODE_BIT) out.readBuffer = s.readBuffer, out.transfer = s.tex.transfer;
  if (mask & GL_MULTISAMPLE_BIT) {
    for (int i = 0; i < 5; ++i) out.multisample[i] = *multisampleSlot(s, i);
    out.sampleCoverageValue = s.sampleCoverageValue;
  }
  if (mask & GL_TEXTURE_BIT) {
    out.activeTexture = s.activeTexture;
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      const TextureUnitState& unit = s.tex.units[size_t(u)];
      TextureUnitSnapshot& o = out.units[size_t(u)];
      o.enabled = unit.enabled, o.env = unit.env, o.texGen = unit.texGen;
      for (int t = 0; t < kTexTargetCount; ++t) {
        o.bound[t] = unit.bound[t]->name;
        o.sampler[t] = unit.bound[t]->sampler;
        o.priority[t] = unit.bound[t]->priority;
      }
    }
  }
}

void restoreAttribs(Context& c, const AttribSnapshot& in) {
  GLState& s = c.st;
  const GLbitfield mask = in.mask;
  if (mask & GL_CURRENT_BIT) s.current = in.current;
  if (mask & GL_ENABLE_BIT) {
    uint32_t dirty;
    for (size_t i = 0; i < std::size(kEnableCaps); ++i) *capabilityFlag(c, kEnableCaps[i], &dirty) = in.enables[i];
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      s.tex.units[size_t(u)].enabled = in.texEnabled[size_t(u)];
      s.tex.units[size_t(u)].texGen.enabled = in.texGenEnabled[size_t(u)];
    }
  }
  if (mask & (GL_ENABLE_BIT | GL_TRANSFORM_BIT)) s.clipPlaneEnabled = in.clipPlaneEnabled;
  if (mask & GL_TRANSFORM_BIT) {
    s.matrixMode = in.matrixMode;
    std::copy(in.clipPlane, in.clipPlane + kMaxClipPlanes, s.clipPlane);
    s.normalize = in.normalize, s.rescaleNormal = in.rescaleNormal;
  }
  if (mask & GL_VIEWPORT_BIT) {
    std::copy(in.viewport, in.viewport + 4, s.viewport);
    std::copy(in.depthRange, in.depthRange + 2, s.depthRange);
  }
  if (mask & GL_POLYGON_BIT) {
    s.cullFaceEnabled = in.cullFaceEnabled, s.polygonSmooth = in.polygonSmooth;
    s.cullFace = in.cullFace, s.frontFace = in.frontFace;
    s.polygonMode[0] = in.polygonMode[0], s.polygonMode[1] = in.polygonMode[1];
  }
  if (mask & GL_SCISSOR_BIT) {
    s.scissorTest = in.scissorTest;
    std::copy(in.scissor, in.scissor + 4, s.scissor);
  }
  if (mask & GL_DEPTH_BUFFER_BIT) {
    s.depthTest = in.depthTest, s.depthMask = in.depthMask, s.depthFunc = in.depthFunc;
    s.clearDepth = in.clearDepth;
  }
  if (mask & GL_COLOR_BUFFER_BIT) {
    std::copy(in.colorMask, in.colorMask + 4, s.colorMask);
    std::copy(in.clearColor, in.clearColor + 4, s.clearColor);
    s.drawBuffer = in.drawBuffer, s.dither = in.dither;
  }
  if (mask & GL_STENCIL_BUFFER_BIT) s.clearStencil = in.clearStencil;
  if (mask & GL_LINE_BIT) s.lineSmooth = in.lineSmooth;
  if (mask & GL_POINT_BIT) s.pointSmooth = in.pointSmooth;
  if (mask & GL_HINT_BIT)
    for (int i = 0; i < 7; ++i) *hintSlot(s, i) = in.hints[i];
  if (mask & GL_LIGHTING_BIT) s.light = in.light, s.shadeModel = in.shadeModel;
  if (mask & GL_PIXEL_MODE_BIT) s.readBuffer = in.readBuffer, s.tex.transfer = in.transfer;
  if (mask & GL_MULTISAMPLE_BIT) {
    for (int i = 0; i < 5; ++i) *multisampleSlot(s, i) = in.multisample[i];
    s.sampleCoverageValue = in.sampleCoverageValue;
  }
  if (mask & GL_TEXTURE_BIT) {
    s.activeTexture = in.activeTexture;
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      TextureUnitState& unit = s.tex.units[size_t(u)];
      const TextureUnitSnapshot& o = in.units[size_t(u)];
      unit.enabled = o.enabled, unit.env = o.env, unit.texGen = o.texGen;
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

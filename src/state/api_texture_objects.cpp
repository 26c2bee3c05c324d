// src/state/api_texture_objects.cpp — texture objects and units: glGenTextures,
// glDeleteTextures, glBindTexture, glIsTexture, glPrioritizeTextures,
// glAreTexturesResident (GL 1.5 §3.8.12), glActiveTexture and glClientActiveTexture (§2.7,
// §3.8.15). Names follow the reference: generated names are reserved but get an object only
// when first bound; new names continue after the highest name ever used.
#include <algorithm>

#include "state/Context.h"
#include "state/TextureApi.h"

using namespace gl_compat;

namespace {

// The object called `name`, or nullptr (name 0 is never an object here).
TextureObject* findObject(TextureState& t, GLuint name) {
  auto it = t.objects.find(name);
  return it == t.objects.end() ? nullptr : it->second.get();
}

// True if `name` is a name in use: generated, or bound at least once.
bool nameInUse(TextureState& t, GLuint name) {
  return name != 0 && (t.objects.count(name) || t.generated.count(name));
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (n < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!textures || n == 0) return;
  TextureState& t = ctx->st.tex;
  if (t.maxName > 0xffffffffu - GLuint(n)) return ctx->recordError(GL_OUT_OF_MEMORY);  // name space exhausted
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = ++t.maxName;
    t.generated[name] = true;
    textures[i] = name;
  }
}

GLAPI void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (n < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!textures) return;
  TextureState& t = ctx->st.tex;
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = textures[i];
    if (name == 0) continue;  // silently ignored, as are unused names (§3.8.12)
    t.generated.erase(name);
    TextureObject* obj = findObject(t, name);
    if (!obj) continue;
    // A bound object reverts every unit's binding of its target to the default object.
    for (auto& u : t.units)
      for (int s = 0; s < kTexTargetCount; ++s)
        if (u.bound[s] == obj) u.bound[s] = &t.defaults[s];
    t.objects.erase(name);
  }
  ctx->markDirty(kDirtyTexture);
}

GLAPI void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const int slot = bindSlot(target);
  if (slot < 0) return ctx->recordError(GL_INVALID_ENUM);
  TextureState& t = ctx->st.tex;
  TextureObject* obj = nullptr;
  if (texture == 0) {
    obj = &t.defaults[slot];
  } else if ((obj = findObject(t, texture))) {
    if (obj->target != slot) return ctx->recordError(GL_INVALID_OPERATION);  // bound once as another target
  } else {
    // First bind creates the object with this target (unused names are accepted, GL 1.5).
    auto made = std::make_unique<TextureObject>();
    made->name = texture;
    made->setTarget(TexTarget(slot));
    obj = made.get();
    t.objects[texture] = std::move(made);
    t.generated.erase(texture);
    t.maxName = std::max(t.maxName, texture);
  }
  t.units[ctx->st.activeTexture].bound[slot] = obj;
  ctx->markDirty(kDirtyTexture);
}

GLAPI GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
  GLC_CONTEXT_OR_RETURN(GL_FALSE);
  GLC_OUTSIDE_BEGIN_END(GL_FALSE);
  return texture != 0 && findObject(ctx->st.tex, texture) ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (n < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!textures || !priorities) return;
  TextureState& t = ctx->st.tex;
  for (GLsizei i = 0; i < n; ++i)  // names that are not objects (and 0) are ignored
    if (TextureObject* obj = findObject(t, textures[i])) obj->priority = std::clamp(priorities[i], 0.0f, 1.0f);
}

GLAPI GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
  GLC_CONTEXT_OR_RETURN(GL_FALSE);
  GLC_OUTSIDE_BEGIN_END(GL_FALSE);
  if (n < 0) {
    ctx->recordError(GL_INVALID_VALUE);
    return GL_FALSE;
  }
  if (!textures) return GL_FALSE;
  TextureState& t = ctx->st.tex;
  // Every object is resident; then, as the spec allows, `residences` is left untouched and
  // TRUE returned. Zero or a name not in use is INVALID_VALUE (probed: FALSE is returned).
  for (GLsizei i = 0; i < n; ++i) {
    if (!nameInUse(t, textures[i])) {
      ctx->recordError(GL_INVALID_VALUE);
      return GL_FALSE;
    }
  }
  (void)residences;
  return GL_TRUE;
}

GLAPI void GLAPIENTRY glActiveTexture(GLenum texture) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  // Units 0..7 exist. (The reference also accepts TEXTURE8..31, its shader image units.)
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + kTextureUnits) return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.activeTexture = texture - GL_TEXTURE0;
  ctx->markDirty(kDirtyTexture);
}

GLAPI void GLAPIENTRY glClientActiveTexture(GLenum texture) {
  GLC_CONTEXT_OR_RETURN();
  // Client state: allowed between glBegin and glEnd (§2.6.3 lists no client commands).
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + kTextureUnits) return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.tex.clientActive = texture - GL_TEXTURE0;
}

}  // extern "C"

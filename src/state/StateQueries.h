// src/state/StateQueries.h — shared between the enable setters and the queries.
#pragma once
#include <string>

#include "state/Context.h"

namespace gl_compat {
GLboolean* capabilityFlag(Context& c, GLenum cap, uint32_t* dirty);
const char* missingCapabilityName(GLenum cap);
int textureTargetBit(GLenum cap);
}  // namespace gl_compat

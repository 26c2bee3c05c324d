// conformance/cases/logicop_modes.cpp — the colour logic op (GL 1.5 §4.1.10, Table 4.3): all
// sixteen operations on a gradient destination, XOR drawn twice restoring the buffer, the
// logic op replacing blending while both are enabled, and the state.
#define GL_GLEXT_PROTOTYPES 1  // GL 1.4 entry points (glext.h) in both builds
#include "CaseUtil.h"

namespace {

void gradient(int w, int h) {
  conf::pixelOrtho(w, h);
  glBegin(GL_QUADS);
  glColor4f(0.9f, 0.1f, 0.3f, 0.2f);
  glVertex2f(0, 0);
  glColor4f(0.1f, 0.8f, 0.2f, 0.9f);
  glVertex2f(float(w), 0);
  glColor4f(0.3f, 0.3f, 0.9f, 0.6f);
  glVertex2f(float(w), float(h));
  glColor4f(1.0f, 1.0f, 0.4f, 0.4f);
  glVertex2f(0, float(h));
  glEnd();
}

void source(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glColor4f(0.2f, 0.6f, 1.0f, 0.25f);
  glVertex2f(x0, y0);
  glColor4f(0.8f, 0.4f, 0.1f, 0.75f);
  glVertex2f(x1, y0);
  glColor4f(1.0f, 0.9f, 0.6f, 1.0f);
  glVertex2f(x1, y1);
  glColor4f(0.5f, 0.1f, 0.7f, 0.5f);
  glVertex2f(x0, y1);
  glEnd();
}

}  // namespace

CONF_CASE(logicop_all_sixteen, "logic-op", 64, 64) {
  gradient(64, 64);
  glEnable(GL_COLOR_LOGIC_OP);
  for (int i = 0; i < 16; ++i) {
    glLogicOp(GLenum(GL_CLEAR + i));
    const float x = float((i % 4) * 16), y = float((i / 4) * 16);
    source(x + 1, y + 1, x + 15, y + 15);
  }
}

// XOR twice with the same source gives the destination back.
CONF_CASE(logicop_xor_twice_restores, "logic-op", 48, 48) {
  gradient(48, 48);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  source(4, 4, 44, 30);
  source(4, 4, 44, 30);
  source(10, 18, 38, 44);  // once: inverted bits here
}

// With both enabled, the logic op replaces blending (§4.1.10); disabling it brings the blend
// back.
CONF_CASE(logicop_replaces_blend, "logic-op blend", 48, 48) {
  gradient(48, 48);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_OR);
  source(2, 2, 46, 22);
  glDisable(GL_COLOR_LOGIC_OP);
  source(2, 26, 46, 46);
}

// INVERT with a colour mask: only the unmasked channels flip.
CONF_CASE(logicop_invert_color_mask, "logic-op colormask", 32, 32) {
  gradient(32, 32);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_INVERT);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  source(0, 0, 32, 32);
}

CONF_CASE(logicop_state_queries, "logic-op state", 8, 8) {
  GLint i = 0;
  glGetIntegerv(GL_LOGIC_OP_MODE, &i);
  conf::record("mode_default", i);
  conf::record("enabled_default", glIsEnabled(GL_COLOR_LOGIC_OP));
  glLogicOp(GL_NAND);
  glGetIntegerv(GL_LOGIC_OP_MODE, &i);
  conf::record("mode", i);
  glLogicOp(GL_ONE);
  conf::record("bad_op_error", glGetError());
  glGetIntegerv(GL_LOGIC_OP_MODE, &i);
  conf::record("mode_kept", i);
  glEnable(GL_COLOR_LOGIC_OP);
  conf::record("enabled", glIsEnabled(GL_COLOR_LOGIC_OP));
  conf::record("index_logic_op", glIsEnabled(GL_INDEX_LOGIC_OP));
}

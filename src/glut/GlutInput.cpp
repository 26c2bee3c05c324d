// src/glut/GlutInput.cpp — delivering keyboard, mouse, motion, wheel and entry events to the
// GLUT callbacks of the window under the pointer, with GLUT's values and coordinates (origin
// at the window's top-left, y down). The X11 backend and the scripted headless input both
// come through here, so a script exercises exactly what a user does.
#include "GlutState.h"

namespace gl_compat::glut {

Window* windowAt(Window& top, int x, int y, int* localX, int* localY) {
  Window* w = &top;
  int lx = x, ly = y;
  for (bool descended = true; descended;) {
    descended = false;
    // The child created last is on top (X11 stacking of GLUT subwindows).
    for (auto it = w->children.rbegin(); it != w->children.rend(); ++it) {
      Window* c = findWindow(*it);
      if (!c || !c->visible) continue;
      if (lx >= c->x && lx < c->x + c->width && ly >= c->y && ly < c->y + c->height) {
        lx -= c->x;
        ly -= c->y;
        w = c;
        descended = true;
        break;
      }
    }
  }
  if (localX) *localX = lx;
  if (localY) *localY = ly;
  return w;
}

// The callbacks differ in signature, so each delivery sets the modifiers around its own call.
template <typename F>
static void withModifiers(Window& w, int modifiers, F&& call) {
  State& s = state();
  makeCurrent(w);
  s.modifiers = modifiers;
  s.inInputCallback = true;
  call();
  s.inInputCallback = false;
}

void deliverKey(Window& top, unsigned char key, bool down, int modifiers) {
  State& s = state();
  int lx = 0, ly = 0;
  Window* w = windowAt(top, s.mouseX, s.mouseY, &lx, &ly);
  auto fn = down ? w->cb.keyboard : w->cb.keyboardUp;
  if (fn) withModifiers(*w, modifiers, [&] { fn(key, lx, ly); });
}

void deliverSpecial(Window& top, int key, bool down, int modifiers) {
  State& s = state();
  int lx = 0, ly = 0;
  Window* w = windowAt(top, s.mouseX, s.mouseY, &lx, &ly);
  auto fn = down ? w->cb.special : w->cb.specialUp;
  if (fn) withModifiers(*w, modifiers, [&] { fn(key, lx, ly); });
}

void deliverMouse(Window& top, int button, bool down, int x, int y, int modifiers) {
  State& s = state();
  s.mouseX = x;
  s.mouseY = y;
  if (button >= 0 && button < 32) {
    if (down) s.buttonsDown |= 1u << button; else s.buttonsDown &= ~(1u << button);
  }
  int lx = 0, ly = 0;
  Window* w = windowAt(top, x, y, &lx, &ly);
  if (w->cb.mouse) withModifiers(*w, modifiers, [&] { w->cb.mouse(button, down ? GLUT_DOWN : GLUT_UP, lx, ly); });
}

void deliverMotion(Window& top, int x, int y) {
  State& s = state();
  s.mouseX = x;
  s.mouseY = y;
  int lx = 0, ly = 0;
  Window* w = windowAt(top, x, y, &lx, &ly);
  auto fn = s.buttonsDown ? w->cb.motion : w->cb.passiveMotion;
  if (fn) withModifiers(*w, s.modifiers, [&] { fn(lx, ly); });
}

void deliverWheel(Window& top, int wheel, int direction, int x, int y, int modifiers) {
  State& s = state();
  s.mouseX = x;
  s.mouseY = y;
  int lx = 0, ly = 0;
  Window* w = windowAt(top, x, y, &lx, &ly);
  if (w->cb.mouseWheel) {
    withModifiers(*w, modifiers, [&] { w->cb.mouseWheel(wheel, direction, lx, ly); });
  } else if (w->cb.mouse && wheel == 0) {
    // Without a wheel callback freeglut reports the wheel as buttons 3 (up) and 4 (down),
    // a press and a release each.
    const int button = direction > 0 ? 3 : 4;
    withModifiers(*w, modifiers, [&] {
      w->cb.mouse(button, GLUT_DOWN, lx, ly);
      w->cb.mouse(button, GLUT_UP, lx, ly);
    });
  }
}

void deliverEntry(Window& top, bool entered) {
  if (top.cb.entry) withModifiers(top, 0, [&] { top.cb.entry(entered ? GLUT_ENTERED : GLUT_LEFT); });
}

void windowResized(Window& top, int width, int height) {
  if (width == top.width && height == top.height) return;
  resizeBuffers(top, width, height);
  if (state().current == top.id) makeCurrent(top);
}

}  // namespace gl_compat::glut

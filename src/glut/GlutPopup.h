// src/glut/GlutPopup.h — GLUT popup menus in a window: opened by the button a menu is attached
// to, drawn into the presented frame (over the program's pixels, never into its GL buffers),
// chosen on release.
#pragma once

#include <cstdint>
#include <vector>

#include "GlutState.h"

namespace gl_compat::glut {
// true: the event belonged to the popup (opened, moved in it, chose or dismissed it).
bool popupHandleButton(Window& top, int button, bool down, int x, int y);
bool popupHandleMotion(Window& top, int x, int y);
// Draws the open popup (if any, and if it belongs to `top`) into a top-down RGBA frame.
void popupDraw(const Window& top, std::vector<uint8_t>& rgba, int width, int height);
}  // namespace gl_compat::glut

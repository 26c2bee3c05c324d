// src/glut/GlutNoWindow.cpp — the backend of a GLUT library built without GLFW (the headless-only
// build against the reference OSMesa, or a machine without libglfw3-dev): opening a display
// fails, so glutInit tells the user to set GL_COMPAT_HEADLESS.
#include "GlutState.h"

namespace gl_compat::glut::backend {
bool init() { return false; }
void openWindow(Window&) {}
void closeWindow(Window&) {}
void setTitle(Window&, const char*) {}
void resize(Window&, int, int) {}
void move(Window&, int, int) {}
void present(Window&) {}
void pollEvents(int) {}
int screenWidth() { return 0; }
int screenHeight() { return 0; }
void setCursor(Window&, int) {}
void warpPointer(Window&, int, int) {}
}  // namespace gl_compat::glut::backend

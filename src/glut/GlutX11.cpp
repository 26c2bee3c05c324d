// src/glut/GlutX11.cpp — the windowed backend: a GLFW window opened with GLFW_NO_API (so GLFW
// never loads the system's libGL, whose gl* symbols would collide with gl_compat's), presented
// by XPutImage of the window's composited colour buffer onto the native X11 window. GLFW events
// become GLUT callbacks through GlutInput.cpp with GLUT's key values and coordinates.
// MIT-SHM is not used: XPutImage of a 300×300 frame over a local socket is well under a
// millisecond-scale cost next to rendering it.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <X11/Xutil.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>

#include "GlutPopup.h"
#include "GlutState.h"

namespace gl_compat::glut {
namespace {

struct Native {
  GC gc = nullptr;
  std::vector<uint32_t> pixels;  // in the visual's layout, top row first
  std::map<int, unsigned char> pressedChars;  // GLFW key → ASCII sent on press (for key-up)
  bool lastKeyRepeat = false;
  int lastMods = 0;
};
std::map<GLFWwindow*, Native> natives;

Window* windowOf(GLFWwindow* g) {
  return findWindow(static_cast<int>(reinterpret_cast<intptr_t>(glfwGetWindowUserPointer(g))));
}

void cursorPos(GLFWwindow* g, int* x, int* y) {
  double dx = 0, dy = 0;
  glfwGetCursorPos(g, &dx, &dy);
  *x = int(std::floor(dx));
  *y = int(std::floor(dy));
}

int specialKey(int key) {
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return GLUT_KEY_F1 + (key - GLFW_KEY_F1);
  switch (key) {
    case GLFW_KEY_LEFT: return GLUT_KEY_LEFT;
    case GLFW_KEY_UP: return GLUT_KEY_UP;
    case GLFW_KEY_RIGHT: return GLUT_KEY_RIGHT;
    case GLFW_KEY_DOWN: return GLUT_KEY_DOWN;
    case GLFW_KEY_PAGE_UP: return GLUT_KEY_PAGE_UP;
    case GLFW_KEY_PAGE_DOWN: return GLUT_KEY_PAGE_DOWN;
    case GLFW_KEY_HOME: return GLUT_KEY_HOME;
    case GLFW_KEY_END: return GLUT_KEY_END;
    case GLFW_KEY_INSERT: return GLUT_KEY_INSERT;
    case GLFW_KEY_NUM_LOCK: return GLUT_KEY_NUM_LOCK;
    case GLFW_KEY_LEFT_SHIFT: return GLUT_KEY_SHIFT_L;
    case GLFW_KEY_RIGHT_SHIFT: return GLUT_KEY_SHIFT_R;
    case GLFW_KEY_LEFT_CONTROL: return GLUT_KEY_CTRL_L;
    case GLFW_KEY_RIGHT_CONTROL: return GLUT_KEY_CTRL_R;
    case GLFW_KEY_LEFT_ALT: return GLUT_KEY_ALT_L;
    case GLFW_KEY_RIGHT_ALT: return GLUT_KEY_ALT_R;
    case GLFW_KEY_LEFT_SUPER: return GLUT_KEY_SUPER_L;
    case GLFW_KEY_RIGHT_SUPER: return GLUT_KEY_SUPER_R;
    default: return -1;
  }
}

// ASCII keys GLFW reports only as key events (no character event): control characters, and
// anything typed with Ctrl or Alt held (GLFW drops those character events).
int asciiFromKey(int key, int scancode, int mods) {
  switch (key) {
    case GLFW_KEY_ESCAPE: return 27;
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER: return 13;
    case GLFW_KEY_TAB: return 9;
    case GLFW_KEY_BACKSPACE: return 8;
    case GLFW_KEY_DELETE: return 127;
    default: break;
  }
  if (!(mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT))) return -1;
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) {
    if (mods & GLFW_MOD_CONTROL) return key - GLFW_KEY_A + 1;  // Ctrl+A is 1, as X11 sends it
    return (mods & GLFW_MOD_SHIFT) ? key : key - GLFW_KEY_A + 'a';
  }
  if (key == GLFW_KEY_SPACE) return ' ';
  const char* name = glfwGetKeyName(key, scancode);
  if (name && name[0] && !name[1]) return static_cast<unsigned char>(name[0]);
  return -1;
}

void onKey(GLFWwindow* g, int key, int scancode, int action, int mods) {
  Window* top = windowOf(g);
  if (!top) return;
  Native& n = natives[g];
  n.lastMods = mods;
  n.lastKeyRepeat = action == GLFW_REPEAT;
  if (action == GLFW_REPEAT && state().ignoreKeyRepeat) return;
  int x = 0, y = 0;
  cursorPos(g, &x, &y);
  state().mouseX = x, state().mouseY = y;
  if (const int sk = specialKey(key); sk >= 0) {
    if (action != GLFW_RELEASE) deliverSpecial(*top, sk, true, mods & 0xF);
    else deliverSpecial(*top, sk, false, mods & 0xF);
    return;
  }
  if (action == GLFW_RELEASE) {
    auto it = n.pressedChars.find(key);
    if (it != n.pressedChars.end()) {
      const unsigned char c = it->second;
      n.pressedChars.erase(it);
      deliverKey(*top, c, false, mods & 0xF);
    }
    return;
  }
  if (const int c = asciiFromKey(key, scancode, mods); c >= 0) {
    n.pressedChars[key] = static_cast<unsigned char>(c);
    deliverKey(*top, static_cast<unsigned char>(c), true, mods & 0xF);
  } else {
    n.pressedChars[key] = 0;  // the character event that follows fills it in
  }
}

void onChar(GLFWwindow* g, unsigned int codepoint) {
  Window* top = windowOf(g);
  if (!top || codepoint > 255) return;
  Native& n = natives[g];
  if (n.lastKeyRepeat && state().ignoreKeyRepeat) return;
  // The key event just before names the key; remember the character for its release.
  for (auto& [key, c] : n.pressedChars)
    if (c == 0) c = static_cast<unsigned char>(codepoint);
  deliverKey(*top, static_cast<unsigned char>(codepoint), true, n.lastMods & 0xF);
}

void onMouseButton(GLFWwindow* g, int button, int action, int mods) {
  Window* top = windowOf(g);
  if (!top) return;
  int x = 0, y = 0;
  cursorPos(g, &x, &y);
  // GLFW: left 0, right 1, middle 2; GLUT: left 0, middle 1, right 2.
  const int glutButton = button == GLFW_MOUSE_BUTTON_RIGHT ? GLUT_RIGHT_BUTTON
                         : button == GLFW_MOUSE_BUTTON_MIDDLE ? GLUT_MIDDLE_BUTTON
                                                              : button;
  const bool down = action == GLFW_PRESS;
  if (popupHandleButton(*top, glutButton, down, x, y)) {
    backend::present(*top);
    return;
  }
  deliverMouse(*top, glutButton, down, x, y, mods & 0xF);
}

void onCursorPos(GLFWwindow* g, double dx, double dy) {
  Window* top = windowOf(g);
  if (!top) return;
  const int x = int(std::floor(dx)), y = int(std::floor(dy));
  if (popupHandleMotion(*top, x, y)) {
    backend::present(*top);
    return;
  }
  deliverMotion(*top, x, y);
}

void onScroll(GLFWwindow* g, double xoff, double yoff) {
  Window* top = windowOf(g);
  if (!top) return;
  int x = 0, y = 0;
  cursorPos(g, &x, &y);
  const int mods = natives[g].lastMods & 0xF;
  if (yoff != 0) deliverWheel(*top, 0, yoff > 0 ? 1 : -1, x, y, mods);
  if (xoff != 0) deliverWheel(*top, 1, xoff > 0 ? 1 : -1, x, y, mods);
}

void onEnter(GLFWwindow* g, int entered) {
  if (Window* top = windowOf(g)) deliverEntry(*top, entered != 0);
}

void onSize(GLFWwindow* g, int width, int height) {
  Window* top = windowOf(g);
  if (top && width > 0 && height > 0) windowResized(*top, width, height);
}

void onRefresh(GLFWwindow* g) {
  if (Window* top = windowOf(g)) backend::present(*top);
}

void onPos(GLFWwindow* g, int x, int y) {
  Window* top = windowOf(g);
  if (!top) return;
  top->x = x, top->y = y;
  if (top->cb.position) {
    makeCurrent(*top);
    top->cb.position(x, y);
  }
}

void onClose(GLFWwindow* g) {
  Window* top = windowOf(g);
  if (!top) return;
  State& s = state();
  const int action = s.actionOnClose;
  destroyWindowTree(top->id);  // calls the close callbacks
  if (action == GLUT_ACTION_EXIT) std::exit(0);
  if (action == GLUT_ACTION_GLUTMAINLOOP_RETURNS) s.leaveMainLoop = true;
}

int shiftOf(unsigned long mask) {
  int s = 0;
  while (mask && !(mask & 1)) mask >>= 1, ++s;
  return s;
}

}  // namespace

namespace backend {

bool init() {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return false;
#ifdef GLFW_PLATFORM
  glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_X11);  // XPutImage needs an X11 window
#endif
  return glfwInit() == GLFW_TRUE;
}

void openWindow(Window& w) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  GLFWwindow* g = glfwCreateWindow(w.width, w.height, w.title.c_str(), nullptr, nullptr);
  if (!g) fatal("glfwCreateWindow failed");
  w.native = g;
  natives[g] = Native{};
  glfwSetWindowUserPointer(g, reinterpret_cast<void*>(static_cast<intptr_t>(w.id)));
  if (w.x >= 0 && w.y >= 0) glfwSetWindowPos(g, w.x, w.y);
  glfwSetKeyCallback(g, onKey);
  glfwSetCharCallback(g, onChar);
  glfwSetMouseButtonCallback(g, onMouseButton);
  glfwSetCursorPosCallback(g, onCursorPos);
  glfwSetScrollCallback(g, onScroll);
  glfwSetCursorEnterCallback(g, onEnter);
  glfwSetWindowSizeCallback(g, onSize);
  glfwSetWindowRefreshCallback(g, onRefresh);
  glfwSetWindowPosCallback(g, onPos);
  glfwSetWindowCloseCallback(g, onClose);
  int fw = 0, fh = 0;
  glfwGetWindowSize(g, &fw, &fh);
  if (fw > 0 && fh > 0 && (fw != w.width || fh != w.height)) resizeBuffers(w, fw, fh);
}

void closeWindow(Window& w) {
  auto* g = static_cast<GLFWwindow*>(w.native);
  auto it = natives.find(g);
  if (it != natives.end()) {
    if (it->second.gc) XFreeGC(glfwGetX11Display(), it->second.gc);
    natives.erase(it);
  }
  glfwDestroyWindow(g);
  w.native = nullptr;
}

void setTitle(Window& w, const char* title) { glfwSetWindowTitle(static_cast<GLFWwindow*>(w.native), title); }
void resize(Window& w, int width, int height) { glfwSetWindowSize(static_cast<GLFWwindow*>(w.native), width, height); }
void move(Window& w, int x, int y) { glfwSetWindowPos(static_cast<GLFWwindow*>(w.native), x, y); }

void present(Window& top) {
  auto* g = static_cast<GLFWwindow*>(top.native);
  if (!g) return;
  Display* dpy = glfwGetX11Display();
  ::Window xw = glfwGetX11Window(g);
  XWindowAttributes attrs;
  if (!XGetWindowAttributes(dpy, xw, &attrs) || !attrs.visual) return;
  Native& n = natives[g];
  if (!n.gc) n.gc = XCreateGC(dpy, xw, 0, nullptr);
  std::vector<uint8_t> rgba = compositeTopDown(top);
  popupDraw(top, rgba, top.width, top.height);
  // Only TrueColor visuals of 24 or 32 bits (every X server of this century); each channel
  // goes to the visual's own mask.
  const Visual* v = attrs.visual;
  const int rs = shiftOf(v->red_mask), gs = shiftOf(v->green_mask), bs = shiftOf(v->blue_mask);
  n.pixels.resize(size_t(top.width) * size_t(top.height));
  for (size_t i = 0; i < n.pixels.size(); ++i)
    n.pixels[i] = (uint32_t(rgba[i * 4]) << rs) | (uint32_t(rgba[i * 4 + 1]) << gs) | (uint32_t(rgba[i * 4 + 2]) << bs);
  XImage* img = XCreateImage(dpy, attrs.visual, unsigned(attrs.depth), ZPixmap, 0,
                             reinterpret_cast<char*>(n.pixels.data()), unsigned(top.width),
                             unsigned(top.height), 32, top.width * 4);
  if (!img) return;
  XPutImage(dpy, xw, n.gc, img, 0, 0, 0, 0, unsigned(top.width), unsigned(top.height));
  img->data = nullptr;  // ours; XDestroyImage would free it
  XDestroyImage(img);
  XFlush(dpy);
}

void pollEvents(int timeoutMs) {
  if (timeoutMs < 0) glfwPollEvents();
  else glfwWaitEventsTimeout(timeoutMs / 1000.0);
}

int screenWidth() {
  const GLFWvidmode* m = glfwGetVideoMode(glfwGetPrimaryMonitor());
  return m ? m->width : 0;
}

int screenHeight() {
  const GLFWvidmode* m = glfwGetVideoMode(glfwGetPrimaryMonitor());
  return m ? m->height : 0;
}

void setCursor(Window& w, int cursor) {
  auto* g = static_cast<GLFWwindow*>(w.native);
  if (cursor == GLUT_CURSOR_NONE) return glfwSetInputMode(g, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
  glfwSetInputMode(g, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
  int shape = GLFW_ARROW_CURSOR;
  switch (cursor) {
    case GLUT_CURSOR_TEXT: shape = GLFW_IBEAM_CURSOR; break;
    case GLUT_CURSOR_CROSSHAIR:
    case GLUT_CURSOR_FULL_CROSSHAIR: shape = GLFW_CROSSHAIR_CURSOR; break;
    case GLUT_CURSOR_UP_DOWN:
    case GLUT_CURSOR_TOP_SIDE:
    case GLUT_CURSOR_BOTTOM_SIDE: shape = GLFW_VRESIZE_CURSOR; break;
    case GLUT_CURSOR_LEFT_RIGHT:
    case GLUT_CURSOR_LEFT_SIDE:
    case GLUT_CURSOR_RIGHT_SIDE: shape = GLFW_HRESIZE_CURSOR; break;
    case GLUT_CURSOR_INFO: shape = GLFW_HAND_CURSOR; break;
    default: break;
  }
  // One standard cursor per shape for the process (GLFW frees them at glfwTerminate).
  static std::map<int, GLFWcursor*> cursors;
  GLFWcursor*& c = cursors[shape];
  if (!c) c = glfwCreateStandardCursor(shape);
  glfwSetCursor(g, c);
}

void warpPointer(Window& w, int x, int y) {
  Window& top = topLevelOf(w);
  int ox = 0, oy = 0;
  for (Window* p = &w; p != &top && p; p = findWindow(p->parent)) ox += p->x, oy += p->y;
  glfwSetCursorPos(static_cast<GLFWwindow*>(top.native), x + ox, y + oy);
}

}  // namespace backend
}  // namespace gl_compat::glut

// src/glut/GlutState.h — the GLUT library's state: windows (each an OSMesa context rendering into
// a buffer we own), menus, timers, the clock and the init values; and the seams between the
// GLUT API (Glut*.cpp), the headless runner (GlutHeadless.cpp) and the X11/GLFW backend
// (GlutX11.cpp).
//
// GLUT is a process-wide API (one current window, one main loop), so this is the one piece of
// global mutable state outside the core's current-context pointer (DESIGN.md "Conventions"); it
// lives only in the GLUT library, never in the core.
#pragma once

#include <GL/freeglut.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gl_compat::glut {

struct Callbacks {
  void (*display)(void) = nullptr;
  void (*reshape)(int, int) = nullptr;
  void (*keyboard)(unsigned char, int, int) = nullptr;
  void (*keyboardUp)(unsigned char, int, int) = nullptr;
  void (*special)(int, int, int) = nullptr;
  void (*specialUp)(int, int, int) = nullptr;
  void (*mouse)(int, int, int, int) = nullptr;
  void (*motion)(int, int) = nullptr;
  void (*passiveMotion)(int, int) = nullptr;
  void (*entry)(int) = nullptr;
  void (*visibility)(int) = nullptr;
  void (*windowStatus)(int) = nullptr;
  void (*mouseWheel)(int, int, int, int) = nullptr;
  void (*close)(void) = nullptr;
  void (*position)(int, int) = nullptr;
};

// A window or subwindow. Pixels: RGBA, GL_UNSIGNED_BYTE, bottom row first (OSMesa's Y-up
// default). `back` is what the context renders into; `front` is what was last presented
// (for a single-buffered window the two are one: front stays empty and back is shown).
struct Window {
  int id = 0;
  int parent = 0;  // 0: a top-level window
  std::vector<int> children;
  int x = 0, y = 0;  // subwindow: position in the parent, GLUT coordinates (top-left origin)
  int width = 300, height = 300;
  unsigned mode = 0;
  std::string title;
  OSMesaContext ctx = nullptr;
  std::vector<uint8_t> back, front;
  Callbacks cb;
  int menu[3] = {0, 0, 0};  // menu attached to the left, middle, right button
  void* userData = nullptr;
  int cursor = GLUT_CURSOR_INHERIT;
  bool needsReshape = true;
  bool mapped = false;  // visibility/window-status callbacks told it is visible
  bool redisplay = true;
  bool visible = true;
  bool fullScreen = false;
  void* native = nullptr;  // the backend's window (GLFWwindow*), top-level windows only

  bool doubleBuffered() const { return (mode & GLUT_DOUBLE) != 0; }
  const std::vector<uint8_t>& shown() const { return doubleBuffered() ? front : back; }
};

struct MenuItem {
  std::string label;
  int value = 0;      // the callback's value, or the submenu id
  bool subMenu = false;
};

struct Menu {
  int id = 0;
  void (*callback)(int) = nullptr;
  std::vector<MenuItem> items;
  void* userData = nullptr;
};

struct Timer {
  int64_t due = 0;  // ms on the GLUT clock
  uint64_t seq = 0; // registration order breaks ties, as freeglut's sorted list does
  void (*callback)(int) = nullptr;
  int value = 0;
};

struct State {
  bool initialized = false;
  int headlessFrames = 0;  // GL_COMPAT_HEADLESS=N; 0: windowed
  int clockStepMs = 16;    // GL_COMPAT_CLOCK_MS
  int64_t virtualClockMs = 0;
  int64_t startRealMs = 0;

  int initX = -1, initY = -1, initWidth = 300, initHeight = 300;
  unsigned initMode = GLUT_RGBA | GLUT_SINGLE;
  int actionOnClose = GLUT_ACTION_EXIT;
  bool ignoreKeyRepeat = false;
  int keyRepeat = GLUT_KEY_REPEAT_DEFAULT;

  std::map<int, std::unique_ptr<Window>> windows;
  int nextWindowId = 1;
  int current = 0;
  std::map<int, std::unique_ptr<Menu>> menus;
  int nextMenuId = 1;
  int currentMenu = 0;
  std::vector<Timer> timers;
  uint64_t timerSeq = 0;
  void (*idle)(void) = nullptr;
  void (*menuStatus)(int, int, int) = nullptr;
  void (*menuState)(int) = nullptr;

  int modifiers = 0;      // valid inside input callbacks (glutGetModifiers)
  bool inInputCallback = false;
  int mouseX = 0, mouseY = 0;
  unsigned buttonsDown = 0;
  bool leaveMainLoop = false;
  bool inMainLoop = false;
  int64_t frame = 0;  // headless frame counter
};

State& state();
Window* findWindow(int id);
Window* currentWindow();
Window& topLevelOf(Window& w);
Menu* findMenu(int id);
int64_t elapsedMs();
void warning(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
[[noreturn]] void fatal(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// Window plumbing (GlutWindow.cpp).
void makeCurrent(Window& w);
void resizeBuffers(Window& w, int width, int height);
void destroyWindowTree(int id);
// The top-level window's picture with its subwindows composited, RGBA, top row first.
std::vector<uint8_t> compositeTopDown(const Window& top);
void presentWindow(Window& w);  // after swap / end of single-buffered display

// The main loop (GlutMain.cpp): one pass of what is due.
void processTimers();
void dispatchReshapesAndDisplays();

// Input delivery (GlutInput.cpp), shared by the backend and the scripted input. Coordinates
// are the top-level window's (top-left origin); each event goes to the deepest visible
// subwindow under the point, with coordinates made relative to it, as GLUT delivers them.
Window* windowAt(Window& top, int x, int y, int* localX, int* localY);
void deliverKey(Window& top, unsigned char key, bool down, int modifiers);
void deliverSpecial(Window& top, int key, bool down, int modifiers);
void deliverMouse(Window& top, int button, bool down, int x, int y, int modifiers);
void deliverMotion(Window& top, int x, int y);
void deliverWheel(Window& top, int wheel, int direction, int x, int y, int modifiers);
void deliverEntry(Window& top, bool entered);
// Reallocates a top-level window for a new size (backend resize events, scripted reshape).
void windowResized(Window& top, int width, int height);

// Headless runner (GlutHeadless.cpp).
void headlessInit();
void headlessApplyInput(int64_t frame);
void headlessWriteFrame(int64_t frame);

// Menus (GlutMenu.cpp): invoke item `value` of menu `menuId` as a selection would.
void selectMenuValue(int menuId, int value);
// The menu attached to `button` of `w` (or one of its ancestors' none: GLUT attaches per window).
int attachedMenu(const Window& w, int button);

// Backend (GlutX11.cpp, or GlutNoWindow.cpp when built without GLFW).
namespace backend {
bool init();
void openWindow(Window& w);
void closeWindow(Window& w);
void setTitle(Window& w, const char* title);
void resize(Window& w, int width, int height);
void move(Window& w, int x, int y);
void present(Window& top);
void pollEvents(int timeoutMs);  // <0: no wait
int screenWidth();
int screenHeight();
void setCursor(Window& w, int cursor);
void warpPointer(Window& w, int x, int y);
}  // namespace backend

}  // namespace gl_compat::glut

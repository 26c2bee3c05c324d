// src/glut/GlutMain.cpp — callbacks, timers, idle and the main loop: glutMainLoop,
// glutMainLoopEvent, glutLeaveMainLoop. One pass (mainLoopPass) runs input, the timers that
// are due, idle, pending reshapes and displays; windowed it waits for events in between,
// headless it is one frame of the virtual clock (GlutHeadless.cpp).
#include <algorithm>
#include <cstdlib>
#include <string_view>

#include "GlutState.h"

namespace gl_compat::glut {

void processTimers() {
  State& s = state();
  const int64_t now = elapsedMs();
  // Only timers registered before this pass may fire in it: a callback that re-arms itself with
  // a zero delay must not loop forever on a virtual clock that stands still.
  const uint64_t seqLimit = s.timerSeq;
  for (;;) {
    auto best = s.timers.end();
    for (auto it = s.timers.begin(); it != s.timers.end(); ++it)
      if (it->due <= now && it->seq < seqLimit &&
          (best == s.timers.end() || it->due < best->due || (it->due == best->due && it->seq < best->seq)))
        best = it;
    if (best == s.timers.end()) break;
    const Timer t = *best;
    s.timers.erase(best);
    if (t.callback) t.callback(t.value);
  }
}

// Each window's reshape (glViewport by default, as freeglut) before its first display and after
// every size change; then the display of every window with a redisplay posted.
void dispatchReshapesAndDisplays() {
  State& s = state();
  std::vector<int> ids;
  for (auto& [id, w] : s.windows) ids.push_back(id);
  for (int id : ids) {
    Window* w = findWindow(id);
    if (!w || !w->needsReshape) continue;
    w->needsReshape = false;
    makeCurrent(*w);
    if (w->cb.reshape) w->cb.reshape(w->width, w->height);
    else glViewport(0, 0, w->width, w->height);
    w->redisplay = true;
    // The first time: the window is now on screen (freeglut reports it after the first
    // configure, before the first display).
    if ((w = findWindow(id)) && !w->mapped) {
      w->mapped = true;
      if (w->cb.windowStatus) w->cb.windowStatus(GLUT_FULLY_RETAINED);
      else if (w->cb.visibility) w->cb.visibility(GLUT_VISIBLE);
    }
  }
  for (int id : ids) {
    Window* w = findWindow(id);
    if (!w || !w->redisplay || !w->visible) continue;
    w->redisplay = false;
    if (!w->cb.display) continue;
    makeCurrent(*w);
    w->cb.display();
    // A single-buffered window shows what display drew when it returns.
    if ((w = findWindow(id)) && !w->doubleBuffered()) presentWindow(*w);
  }
}

static int64_t nextTimerDue() {
  int64_t best = -1;
  for (const Timer& t : state().timers)
    if (best < 0 || t.due < best) best = t.due;
  return best;
}

static bool anyRedisplayPending() {
  for (auto& [id, w] : state().windows)
    if (w->redisplay || w->needsReshape) return true;
  return false;
}

static void leaveIfNoWindows() {
  if (state().windows.empty()) state().leaveMainLoop = true;
}

// One pass of the loop. Headless: one frame, then exit after the last one.
static void mainLoopPass(bool mayWait) {
  State& s = state();
  if (s.headlessFrames > 0) {
    const int64_t frame = s.frame;
    s.virtualClockMs = frame * s.clockStepMs;
    dispatchReshapesAndDisplays();  // frame 0: reshape, then the first display
    headlessApplyInput(frame);
    processTimers();
    if (s.idle) s.idle();
    dispatchReshapesAndDisplays();
    headlessWriteFrame(frame);
    s.frame = frame + 1;
    if (s.frame >= s.headlessFrames) std::exit(0);
    return;
  }
  int timeout = -1;
  if (mayWait && !s.idle && !anyRedisplayPending()) {
    const int64_t due = nextTimerDue();
    timeout = due < 0 ? 100 : int(std::clamp<int64_t>(due - elapsedMs(), 0, 100));
  }
  backend::pollEvents(timeout);
  processTimers();
  if (s.idle) s.idle();
  dispatchReshapesAndDisplays();
  leaveIfNoWindows();
}

}  // namespace gl_compat::glut

using namespace gl_compat::glut;

extern "C" {

FGAPI void FGAPIENTRY glutMainLoop(void) {
  State& s = state();
  if (!s.initialized) fatal("glutMainLoop called before glutInit");
  s.leaveMainLoop = false;
  s.inMainLoop = true;
  while (!s.leaveMainLoop) mainLoopPass(true);
  s.inMainLoop = false;
}

FGAPI void FGAPIENTRY glutMainLoopEvent(void) {
  if (!state().initialized) fatal("glutMainLoopEvent called before glutInit");
  mainLoopPass(false);
}

FGAPI void FGAPIENTRY glutLeaveMainLoop(void) { state().leaveMainLoop = true; }

FGAPI void FGAPIENTRY glutExit(void) {
  std::vector<int> tops;
  for (auto& [id, w] : state().windows)
    if (!w->parent) tops.push_back(id);
  for (int id : tops) destroyWindowTree(id);
  state().leaveMainLoop = true;
}

FGAPI void FGAPIENTRY glutTimerFunc(unsigned int msecs, void (*callback)(int), int value) {
  State& s = state();
  if (!callback) return;
  s.timers.push_back(Timer{elapsedMs() + int64_t(msecs), s.timerSeq++, callback, value});
}

FGAPI void FGAPIENTRY glutIdleFunc(void (*callback)(void)) { state().idle = callback; }

#define GL_COMPAT_GLUT_WINDOW_CALLBACK(api, field, signature)                          \
  FGAPI void FGAPIENTRY api(signature) {                                             \
    if (Window* w = currentWindow()) w->cb.field = callback;                          \
    if (std::string_view(#field) == "display" || std::string_view(#field) == "reshape") \
      if (Window* w = currentWindow()) w->redisplay = true;                           \
  }
#define SIG(...) __VA_ARGS__
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutDisplayFunc, display, SIG(void (*callback)(void)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutReshapeFunc, reshape, SIG(void (*callback)(int, int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutKeyboardFunc, keyboard, SIG(void (*callback)(unsigned char, int, int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutKeyboardUpFunc, keyboardUp, SIG(void (*callback)(unsigned char, int, int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutSpecialFunc, special, SIG(void (*callback)(int, int, int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutSpecialUpFunc, specialUp, SIG(void (*callback)(int, int, int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutMouseFunc, mouse, SIG(void (*callback)(int, int, int, int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutMotionFunc, motion, SIG(void (*callback)(int, int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutPassiveMotionFunc, passiveMotion, SIG(void (*callback)(int, int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutEntryFunc, entry, SIG(void (*callback)(int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutVisibilityFunc, visibility, SIG(void (*callback)(int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutWindowStatusFunc, windowStatus, SIG(void (*callback)(int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutMouseWheelFunc, mouseWheel, SIG(void (*callback)(int, int, int, int)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutCloseFunc, close, SIG(void (*callback)(void)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutWMCloseFunc, close, SIG(void (*callback)(void)))
GL_COMPAT_GLUT_WINDOW_CALLBACK(glutPositionFunc, position, SIG(void (*callback)(int, int)))
#undef SIG
#undef GL_COMPAT_GLUT_WINDOW_CALLBACK

FGAPI void FGAPIENTRY glutMenuStatusFunc(void (*callback)(int, int, int)) { state().menuStatus = callback; }
FGAPI void FGAPIENTRY glutMenuStateFunc(void (*callback)(int)) { state().menuState = callback; }

// Devices that do not exist here: the callbacks are accepted and never called (freeglut's
// behaviour without the device).
FGAPI void FGAPIENTRY glutJoystickFunc(void (*callback)(unsigned int, int, int, int), int pollInterval) {
  (void)callback, (void)pollInterval;
}
FGAPI void FGAPIENTRY glutForceJoystickFunc(void) {}
FGAPI void FGAPIENTRY glutOverlayDisplayFunc(void (*callback)(void)) { (void)callback; }
FGAPI void FGAPIENTRY glutSpaceballMotionFunc(void (*callback)(int, int, int)) { (void)callback; }
FGAPI void FGAPIENTRY glutSpaceballRotateFunc(void (*callback)(int, int, int)) { (void)callback; }
FGAPI void FGAPIENTRY glutSpaceballButtonFunc(void (*callback)(int, int)) { (void)callback; }
FGAPI void FGAPIENTRY glutButtonBoxFunc(void (*callback)(int, int)) { (void)callback; }
FGAPI void FGAPIENTRY glutDialsFunc(void (*callback)(int, int)) { (void)callback; }
FGAPI void FGAPIENTRY glutTabletMotionFunc(void (*callback)(int, int)) { (void)callback; }
FGAPI void FGAPIENTRY glutTabletButtonFunc(void (*callback)(int, int, int, int)) { (void)callback; }
FGAPI void FGAPIENTRY glutMenuDestroyFunc(void (*callback)(void)) { (void)callback; }

}  // extern "C"

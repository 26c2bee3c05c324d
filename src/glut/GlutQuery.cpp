// src/glut/GlutQuery.cpp — glutGet, glutDeviceGet, glutGetModifiers, glutLayerGet,
// glutExtensionSupported, glutSetOption, glutGetProcAddress; and the calls for features that do
// not exist here (overlays, game mode, video resizing, colour maps, joysticks), which behave as
// freeglut does when the feature is absent: queries answer 0/false, setters do nothing.
#include <cstring>

#include "GlutState.h"

using namespace gl_compat::glut;

static int windowBits(const Window& w, GLenum pname) {
  // Asked of the window's own context, so the answer is what it really has.
  const int saved = state().current;
  if (saved != w.id) makeCurrent(const_cast<Window&>(w));
  GLint v = 0;
  glGetIntegerv(pname, &v);
  if (saved != w.id)
    if (Window* s = findWindow(saved)) makeCurrent(*s);
  return v;
}

extern "C" {

FGAPI int FGAPIENTRY glutGet(GLenum query) {
  State& s = state();
  Window* w = currentWindow();
  switch (query) {
    case GLUT_INIT_STATE: return s.initialized;
    case GLUT_ELAPSED_TIME: return int(elapsedMs());
    case GLUT_INIT_WINDOW_X: return s.initX;
    case GLUT_INIT_WINDOW_Y: return s.initY;
    case GLUT_INIT_WINDOW_WIDTH: return s.initWidth;
    case GLUT_INIT_WINDOW_HEIGHT: return s.initHeight;
    case GLUT_INIT_DISPLAY_MODE: return int(s.initMode);
    case GLUT_SCREEN_WIDTH: return s.headlessFrames ? 1920 : backend::screenWidth();
    case GLUT_SCREEN_HEIGHT: return s.headlessFrames ? 1080 : backend::screenHeight();
    // 96 dpi, as an X server without a physical size reports.
    case GLUT_SCREEN_WIDTH_MM: return (s.headlessFrames ? 1920 : backend::screenWidth()) * 254 / 960;
    case GLUT_SCREEN_HEIGHT_MM: return (s.headlessFrames ? 1080 : backend::screenHeight()) * 254 / 960;
    case GLUT_MENU_NUM_ITEMS: {
      Menu* m = findMenu(s.currentMenu);
      return m ? int(m->items.size()) : 0;
    }
    case GLUT_DISPLAY_MODE_POSSIBLE:
      return (s.initMode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE)) == 0;
    case GLUT_ACTION_ON_WINDOW_CLOSE: return s.actionOnClose;
    case GLUT_VERSION: return 30400;  // the freeglut API level these headers follow (3.4.0)
    case GLUT_RENDERING_CONTEXT: return GLUT_CREATE_NEW_CONTEXT;
    case GLUT_DIRECT_RENDERING: return GLUT_FORCE_DIRECT_CONTEXT;
    case GLUT_WINDOW_BORDER_WIDTH:
    case GLUT_WINDOW_BORDER_HEIGHT: return 0;
    default: break;
  }
  if (!w) return 0;
  switch (query) {
    case GLUT_WINDOW_X: return w->x;
    case GLUT_WINDOW_Y: return w->y;
    case GLUT_WINDOW_WIDTH: return w->width;
    case GLUT_WINDOW_HEIGHT: return w->height;
    case GLUT_WINDOW_BUFFER_SIZE:
      return windowBits(*w, GL_RED_BITS) + windowBits(*w, GL_GREEN_BITS) + windowBits(*w, GL_BLUE_BITS) +
             windowBits(*w, GL_ALPHA_BITS);
    case GLUT_WINDOW_STENCIL_SIZE: return windowBits(*w, GL_STENCIL_BITS);
    case GLUT_WINDOW_DEPTH_SIZE: return windowBits(*w, GL_DEPTH_BITS);
    case GLUT_WINDOW_RED_SIZE: return windowBits(*w, GL_RED_BITS);
    case GLUT_WINDOW_GREEN_SIZE: return windowBits(*w, GL_GREEN_BITS);
    case GLUT_WINDOW_BLUE_SIZE: return windowBits(*w, GL_BLUE_BITS);
    case GLUT_WINDOW_ALPHA_SIZE: return windowBits(*w, GL_ALPHA_BITS);
    case GLUT_WINDOW_ACCUM_RED_SIZE: return windowBits(*w, GL_ACCUM_RED_BITS);
    case GLUT_WINDOW_ACCUM_GREEN_SIZE: return windowBits(*w, GL_ACCUM_GREEN_BITS);
    case GLUT_WINDOW_ACCUM_BLUE_SIZE: return windowBits(*w, GL_ACCUM_BLUE_BITS);
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE: return windowBits(*w, GL_ACCUM_ALPHA_BITS);
    case GLUT_WINDOW_DOUBLEBUFFER: return w->doubleBuffered();
    case GLUT_WINDOW_RGBA: return 1;
    case GLUT_WINDOW_PARENT: return w->parent;
    case GLUT_WINDOW_NUM_CHILDREN: return int(w->children.size());
    case GLUT_WINDOW_COLORMAP_SIZE: return 0;
    case GLUT_WINDOW_NUM_SAMPLES: return 0;
    case GLUT_WINDOW_STEREO: return 0;
    case GLUT_WINDOW_CURSOR: return w->cursor;
    case GLUT_WINDOW_FORMAT_ID: return 0;
    case GLUT_WINDOW_SRGB: return 0;
    case GLUT_FULL_SCREEN: return w->fullScreen;
    default: warning("glutGet(): unknown query 0x%x", query); return -1;
  }
}

FGAPI int FGAPIENTRY glutDeviceGet(GLenum query) {
  State& s = state();
  switch (query) {
    case GLUT_HAS_KEYBOARD:
    case GLUT_HAS_MOUSE: return 1;
    case GLUT_NUM_MOUSE_BUTTONS: return 3;
    case GLUT_DEVICE_IGNORE_KEY_REPEAT: return s.ignoreKeyRepeat;
    case GLUT_DEVICE_KEY_REPEAT: return s.keyRepeat;
    case GLUT_HAS_SPACEBALL:
    case GLUT_HAS_DIAL_AND_BUTTON_BOX:
    case GLUT_HAS_TABLET:
    case GLUT_NUM_SPACEBALL_BUTTONS:
    case GLUT_NUM_BUTTON_BOX_BUTTONS:
    case GLUT_NUM_DIALS:
    case GLUT_NUM_TABLET_BUTTONS:
    case GLUT_HAS_JOYSTICK:
    case GLUT_OWNS_JOYSTICK:
    case GLUT_JOYSTICK_BUTTONS:
    case GLUT_JOYSTICK_AXES:
    case GLUT_JOYSTICK_POLL_RATE: return 0;
    default: warning("glutDeviceGet(): unknown query 0x%x", query); return -1;
  }
}

FGAPI int FGAPIENTRY glutGetModifiers(void) {
  State& s = state();
  if (!s.inInputCallback) {
    // GLUT's rule: only meaningful inside a keyboard, special or mouse callback.
    warning("glutGetModifiers() called outside an input callback");
    return 0;
  }
  return s.modifiers;
}

FGAPI int FGAPIENTRY glutLayerGet(GLenum query) {
  switch (query) {
    case GLUT_LAYER_IN_USE: return GLUT_NORMAL;
    case GLUT_TRANSPARENT_INDEX: return -1;
    case GLUT_NORMAL_DAMAGED: return 0;
    case GLUT_OVERLAY_DAMAGED: return -1;
    default: return 0;  // GLUT_OVERLAY_POSSIBLE, GLUT_HAS_OVERLAY: never
  }
}

FGAPI int FGAPIENTRY glutExtensionSupported(const char* extension) {
  if (!extension || !*extension || std::strchr(extension, ' ') || !currentWindow()) return 0;
  const char* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!list) return 0;
  const size_t n = std::strlen(extension);
  for (const char* p = list; (p = std::strstr(p, extension)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  return 0;
}

FGAPI void FGAPIENTRY glutSetOption(GLenum option, int value) {
  State& s = state();
  switch (option) {
    case GLUT_INIT_WINDOW_X: s.initX = value; break;
    case GLUT_INIT_WINDOW_Y: s.initY = value; break;
    case GLUT_INIT_WINDOW_WIDTH: if (value > 0) s.initWidth = value; break;
    case GLUT_INIT_WINDOW_HEIGHT: if (value > 0) s.initHeight = value; break;
    case GLUT_INIT_DISPLAY_MODE: s.initMode = unsigned(value); break;
    case GLUT_ACTION_ON_WINDOW_CLOSE: s.actionOnClose = value; break;
    default: break;  // rendering-context and geometry options: nothing to choose here
  }
}

FGAPI int* FGAPIENTRY glutGetModeValues(GLenum mode, int* size) {
  (void)mode;
  if (size) *size = 0;
  return nullptr;
}

FGAPI GLUTproc FGAPIENTRY glutGetProcAddress(const char* procName) {
  if (!procName) return nullptr;
  return reinterpret_cast<GLUTproc>(OSMesaGetProcAddress(procName));
}

FGAPI void FGAPIENTRY glutSwapInterval(int n) { (void)n; }
FGAPI void FGAPIENTRY glutIgnoreKeyRepeat(int ignore) { state().ignoreKeyRepeat = ignore != 0; }
FGAPI void FGAPIENTRY glutSetKeyRepeat(int mode) { state().keyRepeat = mode; }
FGAPI void FGAPIENTRY glutReportErrors(void) {
  for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) warning("GL error: %s", gluErrorString(e));
}

FGAPI void FGAPIENTRY glutInitContextVersion(int major, int minor) { (void)major, (void)minor; }
FGAPI void FGAPIENTRY glutInitContextFlags(int flags) { (void)flags; }
FGAPI void FGAPIENTRY glutInitContextProfile(int profile) { (void)profile; }
FGAPI void FGAPIENTRY glutInitErrorFunc(void (*callback)(const char*, va_list)) { (void)callback; }
FGAPI void FGAPIENTRY glutInitWarningFunc(void (*callback)(const char*, va_list)) { (void)callback; }

// Overlays: freeglut has none; establishing one is an error it reports and ignores.
FGAPI void FGAPIENTRY glutEstablishOverlay(void) { warning("glutEstablishOverlay(): overlays are not supported"); }
FGAPI void FGAPIENTRY glutRemoveOverlay(void) {}
FGAPI void FGAPIENTRY glutUseLayer(GLenum layer) { (void)layer; }
FGAPI void FGAPIENTRY glutPostOverlayRedisplay(void) {}
FGAPI void FGAPIENTRY glutPostWindowOverlayRedisplay(int window) { (void)window; }
FGAPI void FGAPIENTRY glutShowOverlay(void) {}
FGAPI void FGAPIENTRY glutHideOverlay(void) {}

// Game mode: never possible (the display mode is not changed); entering fails.
FGAPI void FGAPIENTRY glutGameModeString(const char* string) { (void)string; }
FGAPI int FGAPIENTRY glutEnterGameMode(void) { return 0; }
FGAPI void FGAPIENTRY glutLeaveGameMode(void) {}
FGAPI int FGAPIENTRY glutGameModeGet(GLenum query) { return query == GLUT_GAME_MODE_ACTIVE ? 0 : query == GLUT_GAME_MODE_POSSIBLE ? 0 : -1; }

// Video resizing: not possible.
FGAPI int FGAPIENTRY glutVideoResizeGet(GLenum query) { (void)query; return 0; }
FGAPI void FGAPIENTRY glutSetupVideoResizing(void) {}
FGAPI void FGAPIENTRY glutStopVideoResizing(void) {}
FGAPI void FGAPIENTRY glutVideoResize(int x, int y, int width, int height) { (void)x, (void)y, (void)width, (void)height; }
FGAPI void FGAPIENTRY glutVideoPan(int x, int y, int width, int height) { (void)x, (void)y, (void)width, (void)height; }

// Colour index: windows are RGBA only.
FGAPI void FGAPIENTRY glutSetColor(int color, GLfloat r, GLfloat g, GLfloat b) { (void)color, (void)r, (void)g, (void)b; }
FGAPI GLfloat FGAPIENTRY glutGetColor(int color, int component) { (void)color, (void)component; return -1.0f; }
FGAPI void FGAPIENTRY glutCopyColormap(int window) { (void)window; }

// Joysticks: none.
FGAPI int FGAPIENTRY glutJoystickGetNumAxes(int ident) { (void)ident; return 0; }
FGAPI int FGAPIENTRY glutJoystickGetNumButtons(int ident) { (void)ident; return 0; }
FGAPI int FGAPIENTRY glutJoystickNotWorking(int ident) { (void)ident; return 1; }

}  // extern "C"

// src/glut/GlutWindow.cpp — glutInit*, windows and subwindows: each window is an OSMesa context
// rendering into a buffer this file owns; swapping copies the back buffer to the front one and
// presents the top-level window (subwindows composited at their positions), on the screen or,
// headless, into the frame that GlutHeadless.cpp writes.
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "GlutState.h"

namespace gl_compat::glut {

State& state() {
  static State s;
  return s;
}

Window* findWindow(int id) {
  auto it = state().windows.find(id);
  return it == state().windows.end() ? nullptr : it->second.get();
}

Window* currentWindow() { return findWindow(state().current); }

Window& topLevelOf(Window& w) {
  Window* t = &w;
  while (t->parent)
    if (Window* p = findWindow(t->parent)) t = p; else break;
  return *t;
}

static int64_t realMs() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}

int64_t elapsedMs() {
  State& s = state();
  return s.headlessFrames > 0 ? s.virtualClockMs : realMs() - s.startRealMs;
}

void warning(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  std::fprintf(stderr, "gl_compat glut: ");
  std::vfprintf(stderr, fmt, ap);
  std::fprintf(stderr, "\n");
  va_end(ap);
}

void fatal(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  std::fprintf(stderr, "gl_compat glut (fatal): ");
  std::vfprintf(stderr, fmt, ap);
  std::fprintf(stderr, "\n");
  va_end(ap);
  std::exit(1);
}

// The buffer size is bounded so that a bad glutReshapeWindow cannot ask for gigabytes.
static constexpr int kMaxDim = 16384;

void resizeBuffers(Window& w, int width, int height) {
  w.width = width < 1 ? 1 : width > kMaxDim ? kMaxDim : width;
  w.height = height < 1 ? 1 : height > kMaxDim ? kMaxDim : height;
  const size_t bytes = size_t(w.width) * size_t(w.height) * 4;
  w.back.assign(bytes, 0);
  if (w.doubleBuffered()) w.front.assign(bytes, 0); else w.front.clear();
  w.needsReshape = true;
  w.redisplay = true;
}

void makeCurrent(Window& w) {
  state().current = w.id;
  if (!OSMesaMakeCurrent(w.ctx, w.back.data(), GL_UNSIGNED_BYTE, w.width, w.height))
    warning("OSMesaMakeCurrent failed for window %d (%dx%d)", w.id, w.width, w.height);
}

static Window& createWindowCommon(int parent, int x, int y, int width, int height) {
  State& s = state();
  if (!s.initialized) fatal("glutCreateWindow called before glutInit");
  auto w = std::make_unique<Window>();
  w->id = s.nextWindowId++;
  w->parent = parent;
  w->x = x;
  w->y = y;
  w->mode = s.initMode;
  const int depth = (w->mode & GLUT_DEPTH) ? 24 : 0;
  const int stencil = (w->mode & GLUT_STENCIL) ? 8 : 0;
  const int accum = (w->mode & GLUT_ACCUM) ? 16 : 0;
  w->ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, nullptr);
  if (!w->ctx) fatal("cannot create a rendering context for mode 0x%x", w->mode);
  resizeBuffers(*w, width, height);
  Window& ref = *w;
  s.windows[ref.id] = std::move(w);
  if (Window* p = findWindow(parent)) p->children.push_back(ref.id);
  makeCurrent(ref);
  return ref;
}

void presentWindow(Window& w) {
  // Rendering may be held back until a flush (src/raster/Framebuffer.cpp flushToUser).
  if (state().current == w.id) glFinish();
  if (w.doubleBuffered()) w.front = w.back;
  Window& top = topLevelOf(w);
  if (state().headlessFrames == 0 && top.native) backend::present(top);
}

static void compositeInto(const Window& w, std::vector<uint8_t>& out, int outW, int outH, int ox, int oy) {
  // ox, oy: the window's top-left in the output, top-left origin.
  const std::vector<uint8_t>& src = w.shown();
  if (src.size() == size_t(w.width) * size_t(w.height) * 4) {
    for (int row = 0; row < w.height; ++row) {
      const int dy = oy + row;
      if (dy < 0 || dy >= outH) continue;
      const uint8_t* s = src.data() + size_t(w.height - 1 - row) * size_t(w.width) * 4;
      for (int col = 0; col < w.width; ++col) {
        const int dx = ox + col;
        if (dx < 0 || dx >= outW) continue;
        std::memcpy(out.data() + (size_t(dy) * size_t(outW) + size_t(dx)) * 4, s + size_t(col) * 4, 4);
      }
    }
  }
  for (int c : w.children)
    if (const Window* cw = findWindow(c); cw && cw->visible)
      compositeInto(*cw, out, outW, outH, ox + cw->x, oy + cw->y);
}

std::vector<uint8_t> compositeTopDown(const Window& top) {
  std::vector<uint8_t> out(size_t(top.width) * size_t(top.height) * 4, 0);
  compositeInto(top, out, top.width, top.height, 0, 0);
  return out;
}

void destroyWindowTree(int id) {
  Window* w = findWindow(id);
  if (!w) return;
  for (int c : std::vector<int>(w->children)) destroyWindowTree(c);
  if (w->cb.close) {
    const int saved = state().current;
    makeCurrent(*w);
    w->cb.close();
    if (saved != id && findWindow(saved)) makeCurrent(*findWindow(saved));
  }
  if (Window* p = findWindow(w->parent)) std::erase(p->children, id);
  if (w->native) backend::closeWindow(*w);
  if (OSMesaGetCurrentContext() == w->ctx) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(w->ctx);
  state().windows.erase(id);
  if (state().current == id) state().current = 0;
}

static int parseIntEnv(const char* name, int fallback, int lo, int hi) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (*end || n < lo || n > hi) {
    warning("%s=%s is not a number in [%d, %d]; using %d", name, v, lo, hi, fallback);
    return fallback;
  }
  return int(n);
}

}  // namespace gl_compat::glut

using namespace gl_compat::glut;

extern "C" {

FGAPI void FGAPIENTRY glutInit(int* pargc, char** argv) {
  State& s = state();
  if (s.initialized) fatal("illegal glutInit() reinitialization attempt");
  s.initialized = true;
  s.startRealMs = realMs();
  s.headlessFrames = parseIntEnv("GL_COMPAT_HEADLESS", 0, 0, 1000000);
  s.clockStepMs = parseIntEnv("GL_COMPAT_CLOCK_MS", 16, 0, 3600000);
  // GLUT's own command-line options: take out those that take an argument (X11 ones are
  // accepted and ignored; -geometry is honoured).
  if (pargc && argv) {
    int out = 1;
    for (int i = 1; i < *pargc; ++i) {
      const char* a = argv[i];
      if (!a) continue;
      if (!std::strcmp(a, "-geometry") && i + 1 < *pargc) {
        int w = 0, h = 0, x = 0, y = 0;
        const int n = std::sscanf(argv[++i], "%dx%d+%d+%d", &w, &h, &x, &y);
        if (n >= 2 && w > 0 && h > 0) { s.initWidth = w; s.initHeight = h; }
        if (n == 4) { s.initX = x; s.initY = y; }
      } else if (!std::strcmp(a, "-display") && i + 1 < *pargc) {
        ++i;
      } else if (!std::strcmp(a, "-direct") || !std::strcmp(a, "-indirect") || !std::strcmp(a, "-iconic") ||
                 !std::strcmp(a, "-gldebug") || !std::strcmp(a, "-sync")) {
      } else {
        argv[out++] = argv[i];
      }
    }
    if (out < *pargc) argv[out] = nullptr;
    *pargc = out;
  }
  if (s.headlessFrames > 0) headlessInit();
  else if (!backend::init()) fatal("cannot open a display (set GL_COMPAT_HEADLESS=N to render headless)");
}

FGAPI void FGAPIENTRY glutInitWindowPosition(int x, int y) {
  state().initX = x;
  state().initY = y;
}

FGAPI void FGAPIENTRY glutInitWindowSize(int width, int height) {
  if (width > 0 && height > 0) {
    state().initWidth = width;
    state().initHeight = height;
  }
}

FGAPI void FGAPIENTRY glutInitDisplayMode(unsigned int mode) { state().initMode = mode; }

FGAPI void FGAPIENTRY glutInitDisplayString(const char* s) {
  // The common words; anything else keeps its default (freeglut warns the same way).
  if (!s) return;
  unsigned mode = 0;
  if (std::strstr(s, "double")) mode |= GLUT_DOUBLE;
  if (std::strstr(s, "depth")) mode |= GLUT_DEPTH;
  if (std::strstr(s, "stencil")) mode |= GLUT_STENCIL;
  if (std::strstr(s, "acc")) mode |= GLUT_ACCUM;
  if (std::strstr(s, "alpha")) mode |= GLUT_ALPHA;
  state().initMode = mode;
}

FGAPI int FGAPIENTRY glutCreateWindow(const char* title) {
  State& s = state();
  Window& w = createWindowCommon(0, s.initX, s.initY, s.initWidth, s.initHeight);
  w.title = title ? title : "";
  if (s.headlessFrames == 0) backend::openWindow(w);
  return w.id;
}

FGAPI int FGAPIENTRY glutCreateSubWindow(int parent, int x, int y, int width, int height) {
  Window* p = findWindow(parent);
  if (!p) {
    warning("glutCreateSubWindow: no window %d", parent);
    return 0;
  }
  // Negative position or size count from the parent's far edge (freeglut).
  if (x < 0) x = p->width + x;
  if (y < 0) y = p->height + y;
  if (width < 0) width = p->width - x + width;
  if (height < 0) height = p->height - y + height;
  return createWindowCommon(parent, x, y, width, height).id;
}

FGAPI void FGAPIENTRY glutDestroyWindow(int id) {
  Window* w = findWindow(id);
  if (!w) return warning("glutDestroyWindow: no window %d", id);
  destroyWindowTree(id);
}

FGAPI void FGAPIENTRY glutSetWindow(int id) {
  Window* w = findWindow(id);
  if (!w) return warning("glutSetWindow: window %d does not exist", id);
  if (state().current != id) makeCurrent(*w);
}

FGAPI int FGAPIENTRY glutGetWindow(void) { return currentWindow() ? state().current : 0; }

FGAPI void FGAPIENTRY glutSetWindowTitle(const char* title) {
  Window* w = currentWindow();
  if (!w || w->parent) return;
  w->title = title ? title : "";
  if (w->native) backend::setTitle(*w, w->title.c_str());
}

FGAPI void FGAPIENTRY glutSetIconTitle(const char* title) { (void)title; }

FGAPI void FGAPIENTRY glutReshapeWindow(int width, int height) {
  Window* w = currentWindow();
  if (!w || width < 1 || height < 1) return;
  if (w->native) backend::resize(*w, width, height);  // the backend's size event reshapes
  else {
    resizeBuffers(*w, width, height);
    makeCurrent(*w);
  }
}

FGAPI void FGAPIENTRY glutPositionWindow(int x, int y) {
  Window* w = currentWindow();
  if (!w) return;
  w->x = x;
  w->y = y;
  if (w->parent) {
    if (Window* p = findWindow(w->parent)) p->redisplay = true;
  } else if (w->native) {
    backend::move(*w, x, y);
  }
}

FGAPI void FGAPIENTRY glutShowWindow(void) {
  if (Window* w = currentWindow()) w->visible = true, w->redisplay = true;
}
FGAPI void FGAPIENTRY glutHideWindow(void) {
  if (Window* w = currentWindow()) w->visible = false;
}
FGAPI void FGAPIENTRY glutIconifyWindow(void) {}
FGAPI void FGAPIENTRY glutPushWindow(void) {}
FGAPI void FGAPIENTRY glutPopWindow(void) {}

FGAPI void FGAPIENTRY glutFullScreen(void) {
  Window* w = currentWindow();
  if (!w || w->parent) return;
  w->fullScreen = true;
  if (w->native) backend::resize(*w, backend::screenWidth(), backend::screenHeight());
}
FGAPI void FGAPIENTRY glutLeaveFullScreen(void) {
  if (Window* w = currentWindow()) w->fullScreen = false;
}
FGAPI void FGAPIENTRY glutFullScreenToggle(void) {
  Window* w = currentWindow();
  if (!w) return;
  if (w->fullScreen) glutLeaveFullScreen(); else glutFullScreen();
}

FGAPI void FGAPIENTRY glutPostWindowRedisplay(int id) {
  if (Window* w = findWindow(id)) w->redisplay = true;
}

FGAPI void FGAPIENTRY glutPostRedisplay(void) {
  if (Window* w = currentWindow()) w->redisplay = true;
}

FGAPI void FGAPIENTRY glutSwapBuffers(void) {
  Window* w = currentWindow();
  if (!w) return;
  glFlush();
  if (w->doubleBuffered()) presentWindow(*w);
}

FGAPI void FGAPIENTRY glutWarpPointer(int x, int y) {
  Window* w = currentWindow();
  if (!w) return;
  if (w->native) backend::warpPointer(*w, x, y);
  state().mouseX = x;
  state().mouseY = y;
}

FGAPI void FGAPIENTRY glutSetCursor(int cursor) {
  Window* w = currentWindow();
  if (!w) return;
  w->cursor = cursor;
  if (Window& top = topLevelOf(*w); top.native) backend::setCursor(top, cursor);
}

FGAPI void* FGAPIENTRY glutGetWindowData(void) {
  Window* w = currentWindow();
  return w ? w->userData : nullptr;
}
FGAPI void FGAPIENTRY glutSetWindowData(void* data) {
  if (Window* w = currentWindow()) w->userData = data;
}

}  // extern "C"

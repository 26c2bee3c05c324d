// src/glut/GlutHeadless.cpp — the headless runner (GL_COMPAT_HEADLESS=N): no display, no GLFW.
// The loop (GlutMain.cpp) runs N frames on a virtual clock of GL_COMPAT_CLOCK_MS per frame;
// this file parses the scripted input GL_COMPAT_INPUT, delivers each event at its frame, and
// writes every frame of the first top-level window (its subwindows composited) as a PNG through
// OpenImageIO to the printf-style pattern GL_COMPAT_OUTPUT (default "frame%03d.png").
//
// GL_COMPAT_INPUT: events separated by ';', each FRAME:KIND[:ARGS]
//   key:C            keyboard down then up; C is one character, a decimal code of 2+ digits
//                    ("27"), or esc/enter/tab/space/backspace/delete/semicolon/colon;
//                    prefixes shift+ ctrl+ alt+ set glutGetModifiers (ctrl+a sends 1 as GLUT does)
//   special:K        special down then up; K is f1..f12, left, up, right, down, page_up,
//                    page_down, home, end, insert, or a number; modifier prefixes as for key
//   mouse:B,S,X,Y    button B (0/1/2 or left/middle/right), S down|up, at X,Y (top-left origin)
//   motion:X,Y       pointer motion (motion callback while a button is down, passive otherwise)
//   wheel:W,D,X,Y    wheel W turned in direction D (+1/-1)
//   menu:V           selects value V of the menu attached to the right button of the window
//                    under the pointer (else the left, then the middle one; else the current menu)
//   menu:M,V         selects value V of menu M
//   reshape:W,H      the first top-level window is resized to W×H
// Events run at the start of their frame, after the reshape/display pending from before,
// in the order written. A malformed event is reported once and skipped.
#include <OpenImageIO/imageio.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "GlutState.h"

namespace gl_compat::glut {
namespace {

struct Event {
  int64_t frame = 0;
  std::string kind;
  std::vector<std::string> args;
};

struct Headless {
  std::string pattern = "frame%03d.png";
  std::vector<Event> events;
} h;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) return out;
    start = p + 1;
  }
}

bool toInt(const std::string& s, long* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (*end) return false;
  *out = v;
  return true;
}

// A pattern may hold one integer conversion (%d, %03d, %i, %u) and any number of %%; anything
// else would make snprintf read arguments that are not there, so such a pattern is refused.
bool validPattern(const std::string& p) {
  int conversions = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%') continue;
    if (++i < p.size() && p[i] == '%') continue;
    while (i < p.size() && (p[i] == '0' || p[i] == '-' || p[i] == '+' || p[i] == ' ')) ++i;
    while (i < p.size() && std::isdigit(static_cast<unsigned char>(p[i]))) ++i;
    if (i >= p.size() || (p[i] != 'd' && p[i] != 'i' && p[i] != 'u')) return false;
    ++conversions;
  }
  return conversions <= 1;
}

int parseModifiers(std::string& spec) {
  int mods = 0;
  for (;;) {
    if (spec.size() > 6 && spec.rfind("shift+", 0) == 0) mods |= GLUT_ACTIVE_SHIFT, spec.erase(0, 6);
    else if (spec.size() > 5 && spec.rfind("ctrl+", 0) == 0) mods |= GLUT_ACTIVE_CTRL, spec.erase(0, 5);
    else if (spec.size() > 4 && spec.rfind("alt+", 0) == 0) mods |= GLUT_ACTIVE_ALT, spec.erase(0, 4);
    else return mods;
  }
}

bool parseKey(std::string spec, unsigned char* key, int* mods) {
  *mods = parseModifiers(spec);
  static const struct { const char* name; int code; } names[] = {
      {"esc", 27}, {"escape", 27}, {"enter", 13}, {"return", 13}, {"tab", 9}, {"space", 32},
      {"backspace", 8}, {"delete", 127}, {"semicolon", ';'}, {"colon", ':'}};
  long code = -1;
  if (spec.size() == 1) code = static_cast<unsigned char>(spec[0]);
  else if (!toInt(spec, &code))
    for (auto& n : names)
      if (spec == n.name) code = n.code;
  if (code < 0 || code > 255) return false;
  if ((*mods & GLUT_ACTIVE_CTRL) && std::isalpha(int(code))) code = std::toupper(int(code)) - 'A' + 1;
  *key = static_cast<unsigned char>(code);
  return true;
}

bool parseSpecial(std::string spec, int* key, int* mods) {
  *mods = parseModifiers(spec);
  static const struct { const char* name; int code; } names[] = {
      {"left", GLUT_KEY_LEFT}, {"up", GLUT_KEY_UP}, {"right", GLUT_KEY_RIGHT},
      {"down", GLUT_KEY_DOWN}, {"page_up", GLUT_KEY_PAGE_UP}, {"page_down", GLUT_KEY_PAGE_DOWN},
      {"home", GLUT_KEY_HOME}, {"end", GLUT_KEY_END}, {"insert", GLUT_KEY_INSERT}};
  for (auto& n : names)
    if (spec == n.name) return *key = n.code, true;
  long v = 0;
  if ((spec.size() == 2 || spec.size() == 3) && spec[0] == 'f' && toInt(spec.substr(1), &v) && v >= 1 && v <= 12)
    return *key = int(v), true;
  if (toInt(spec, &v) && v >= 0 && v < 0x10000) return *key = int(v), true;
  return false;
}

int parseButton(const std::string& s) {
  if (s == "left") return GLUT_LEFT_BUTTON;
  if (s == "middle") return GLUT_MIDDLE_BUTTON;
  if (s == "right") return GLUT_RIGHT_BUTTON;
  long v = -1;
  return toInt(s, &v) && v >= 0 && v < 32 ? int(v) : -1;
}

Window* firstTopLevel() {
  for (auto& [id, w] : state().windows)
    if (!w->parent) return w.get();
  return nullptr;
}

void bad(const Event& e, const char* why) {
  warning("GL_COMPAT_INPUT: frame %lld %s: %s; skipped", static_cast<long long>(e.frame), e.kind.c_str(), why);
}

void apply(const Event& e) {
  Window* top = firstTopLevel();
  if (!top) return;
  State& s = state();
  const auto& a = e.args;
  long n[4] = {0, 0, 0, 0};
  if (e.kind == "key" && a.size() == 1) {
    unsigned char key = 0;
    int mods = 0;
    if (!parseKey(a[0], &key, &mods)) return bad(e, "unknown key");
    deliverKey(*top, key, true, mods);
    if ((top = firstTopLevel())) deliverKey(*top, key, false, mods);
  } else if (e.kind == "special" && a.size() == 1) {
    int key = 0, mods = 0;
    if (!parseSpecial(a[0], &key, &mods)) return bad(e, "unknown special key");
    deliverSpecial(*top, key, true, mods);
    if ((top = firstTopLevel())) deliverSpecial(*top, key, false, mods);
  } else if (e.kind == "mouse" && a.size() == 4) {
    const int button = parseButton(a[0]);
    if (button < 0 || (a[1] != "down" && a[1] != "up") || !toInt(a[2], &n[0]) || !toInt(a[3], &n[1]))
      return bad(e, "expected mouse:BUTTON,down|up,X,Y");
    deliverMouse(*top, button, a[1] == "down", int(n[0]), int(n[1]), 0);
  } else if (e.kind == "motion" && a.size() == 2) {
    if (!toInt(a[0], &n[0]) || !toInt(a[1], &n[1])) return bad(e, "expected motion:X,Y");
    deliverMotion(*top, int(n[0]), int(n[1]));
  } else if (e.kind == "wheel" && a.size() == 4) {
    for (int i = 0; i < 4; ++i)
      if (!toInt(a[size_t(i)], &n[i])) return bad(e, "expected wheel:WHEEL,DIR,X,Y");
    deliverWheel(*top, int(n[0]), n[1] >= 0 ? 1 : -1, int(n[2]), int(n[3]), 0);
  } else if (e.kind == "menu" && (a.size() == 1 || a.size() == 2)) {
    for (size_t i = 0; i < a.size(); ++i)
      if (!toInt(a[i], &n[i])) return bad(e, "expected menu:VALUE or menu:MENU,VALUE");
    int menu = 0;
    if (a.size() == 2) menu = int(n[0]);
    else {
      Window* w = windowAt(*top, s.mouseX, s.mouseY, nullptr, nullptr);
      for (int b : {GLUT_RIGHT_BUTTON, GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON})
        if (!menu) menu = attachedMenu(*w, b);
      if (!menu) menu = s.currentMenu;
    }
    if (!findMenu(menu)) return bad(e, "no such menu");
    selectMenuValue(menu, int(a.size() == 2 ? n[1] : n[0]));
  } else if (e.kind == "reshape" && a.size() == 2) {
    if (!toInt(a[0], &n[0]) || !toInt(a[1], &n[1]) || n[0] < 1 || n[1] < 1 || n[0] > 16384 || n[1] > 16384)
      return bad(e, "expected reshape:W,H");
    windowResized(*top, int(n[0]), int(n[1]));
  } else {
    bad(e, "unknown event or wrong number of arguments");
  }
}

}  // namespace

void headlessInit() {
  if (const char* out = std::getenv("GL_COMPAT_OUTPUT"); out && *out) {
    if (validPattern(out)) h.pattern = out;
    else warning("GL_COMPAT_OUTPUT=%s: only one %%d-style conversion is allowed; using %s", out, h.pattern.c_str());
  }
  if (const char* in = std::getenv("GL_COMPAT_INPUT"); in && *in) {
    for (const std::string& item : split(in, ';')) {
      if (item.empty()) continue;
      const size_t c1 = item.find(':');
      long frame = 0;
      if (c1 == std::string::npos || !toInt(item.substr(0, c1), &frame) || frame < 0) {
        warning("GL_COMPAT_INPUT: '%s' does not start with FRAME:; skipped", item.c_str());
        continue;
      }
      Event e;
      e.frame = frame;
      const size_t c2 = item.find(':', c1 + 1);
      e.kind = item.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1);
      if (c2 != std::string::npos) {
        const std::string args = item.substr(c2 + 1);
        // A key event's argument is one token even when it is ',' itself.
        if (e.kind == "key" || e.kind == "special") e.args = {args};
        else e.args = split(args, ',');
      }
      h.events.push_back(std::move(e));
    }
  }
}

void headlessApplyInput(int64_t frame) {
  for (const Event& e : h.events)
    if (e.frame == frame) apply(e);
}

void headlessWriteFrame(int64_t frame) {
  Window* top = firstTopLevel();
  if (!top) return;
  const std::vector<uint8_t> pixels = compositeTopDown(*top);
  std::vector<char> name(h.pattern.size() + 32);
  std::snprintf(name.data(), name.size(), h.pattern.c_str(), int(frame));
  auto out = OIIO::ImageOutput::create(name.data());
  if (!out) return warning("cannot write %s: %s", name.data(), OIIO::geterror().c_str());
  // Alpha is written as rendered (a window without GLUT_ALPHA renders 1 unless it clears to
  // something else); the window test compares RGB only.
  OIIO::ImageSpec spec(top->width, top->height, 4, OIIO::TypeDesc::UINT8);
  if (!out->open(name.data(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()))
    warning("cannot write %s: %s", name.data(), out->geterror().c_str());
  out->close();
}

}  // namespace gl_compat::glut

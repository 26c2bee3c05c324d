// src/glut/GlutPopup.cpp — the popup menu of a window (GlutPopup.h). Press the attached button:
// the menu opens at the pointer; move over the entries; release over an entry to choose it
// (over a submenu entry, the submenu opens beside it and stays open until a click chooses or
// dismisses it); release elsewhere dismisses it. Drawn with GLUT_BITMAP_8_BY_13 in grey and
// black, as GLUT's own X11 menus look.
#include <algorithm>
#include <cstring>

#include "GlutFonts.h"
#include "GlutPopup.h"

namespace gl_compat::glut {
namespace {

constexpr int kItemHeight = 18, kPadX = 6;

struct Level {
  int menu = 0;
  int x = 0, y = 0;  // top-left in the top-level window
  int width = 0;
};

struct Popup {
  int window = 0;  // top-level window showing it; 0: closed
  int button = -1;
  std::vector<Level> levels;
  int hoverLevel = -1, hoverItem = -1;
  bool sticky = false;  // a submenu was opened: wait for a click
} p;

int textWidth(const std::string& s) {
  int w = 0;
  for (unsigned char c : s)
    if (const BitmapGlyph* g = bitmapGlyph(kBitmap8By13, c)) w += int(g->advance);
    else w += 8;
  return w;
}

Level makeLevel(int menuId, int x, int y) {
  Level l{menuId, x, y, 60};
  if (Menu* m = findMenu(menuId))
    for (const MenuItem& i : m->items) l.width = std::max(l.width, textWidth(i.label) + 2 * kPadX + (i.subMenu ? 12 : 0));
  return l;
}

void hitTest(int x, int y) {
  p.hoverLevel = p.hoverItem = -1;
  for (int li = int(p.levels.size()) - 1; li >= 0; --li) {
    const Level& l = p.levels[size_t(li)];
    Menu* m = findMenu(l.menu);
    if (!m) continue;
    if (x >= l.x && x < l.x + l.width && y >= l.y && y < l.y + int(m->items.size()) * kItemHeight) {
      p.hoverLevel = li;
      p.hoverItem = (y - l.y) / kItemHeight;
      return;
    }
  }
}

void setMenuStatus(bool inUse, int x, int y) {
  State& s = state();
  if (s.menuState) s.menuState(inUse ? GLUT_MENU_IN_USE : GLUT_MENU_NOT_IN_USE);
  if (s.menuStatus) s.menuStatus(inUse ? GLUT_MENU_IN_USE : GLUT_MENU_NOT_IN_USE, x, y);
}

void close() {
  p = Popup{};
}

// Release (or click, when sticky) at x,y: choose, open a submenu, or dismiss.
void choose(int x, int y) {
  hitTest(x, y);
  if (p.hoverLevel < 0) {
    close();
    setMenuStatus(false, x, y);
    return;
  }
  Level l = p.levels[size_t(p.hoverLevel)];
  Menu* m = findMenu(l.menu);
  if (!m || p.hoverItem >= int(m->items.size())) return close();
  const MenuItem item = m->items[size_t(p.hoverItem)];
  if (item.subMenu) {
    p.levels.resize(size_t(p.hoverLevel) + 1);
    p.levels.push_back(makeLevel(item.value, l.x + l.width, l.y + p.hoverItem * kItemHeight));
    p.sticky = true;
    return;
  }
  close();
  Menu* chosen = findMenu(l.menu);
  if (!chosen || !chosen->callback) return;
  State& s = state();
  setMenuStatus(false, x, y);
  const int saved = s.currentMenu;
  s.currentMenu = l.menu;
  chosen->callback(item.value);
  if (findMenu(saved)) s.currentMenu = saved;
}

void fillRect(std::vector<uint8_t>& rgba, int w, int h, int x0, int y0, int x1, int y1, uint8_t v) {
  for (int y = std::max(0, y0); y < std::min(h, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(w, x1); ++x) {
      uint8_t* px = rgba.data() + (size_t(y) * size_t(w) + size_t(x)) * 4;
      px[0] = px[1] = px[2] = v;
      px[3] = 255;
    }
}

void drawText(std::vector<uint8_t>& rgba, int w, int h, int x, int baseline, const std::string& s, uint8_t v) {
  for (unsigned char c : s) {
    const BitmapGlyph* g = bitmapGlyph(kBitmap8By13, c);
    if (!g) {
      x += 8;
      continue;
    }
    const int stride = (g->width + 7) / 8;
    for (int row = 0; row < g->height; ++row)
      for (int col = 0; col < g->width; ++col) {
        if (!(g->bits[row * stride + col / 8] & (0x80 >> (col % 8)))) continue;
        // Row 0 of the glyph is its bottom row (glBitmap order); y grows downwards here.
        const int px = x - int(g->xorig) + col, py = baseline + int(g->yorig) - row;
        if (px >= 0 && px < w && py >= 0 && py < h) {
          uint8_t* d = rgba.data() + (size_t(py) * size_t(w) + size_t(px)) * 4;
          d[0] = d[1] = d[2] = v;
        }
      }
    x += int(g->advance);
  }
}

}  // namespace

bool popupHandleButton(Window& top, int button, bool down, int x, int y) {
  if (p.window == top.id) {
    if (!down && (!p.sticky || button == p.button)) {
      if (!p.sticky || down == false) choose(x, y);
    }
    return true;
  }
  if (!down || p.window) return false;
  Window* w = windowAt(top, x, y, nullptr, nullptr);
  const int menu = attachedMenu(*w, button);
  if (!menu) return false;
  p.window = top.id;
  p.button = button;
  p.levels = {makeLevel(menu, x, y)};
  setMenuStatus(true, x, y);
  hitTest(x, y);
  return true;
}

bool popupHandleMotion(Window& top, int x, int y) {
  if (p.window != top.id) return false;
  hitTest(x, y);
  return true;
}

void popupDraw(const Window& top, std::vector<uint8_t>& rgba, int width, int height) {
  if (p.window != top.id) return;
  for (size_t li = 0; li < p.levels.size(); ++li) {
    const Level& l = p.levels[li];
    Menu* m = findMenu(l.menu);
    if (!m) continue;
    const int h = int(m->items.size()) * kItemHeight;
    fillRect(rgba, width, height, l.x - 1, l.y - 1, l.x + l.width + 1, l.y + h + 1, 0);
    fillRect(rgba, width, height, l.x, l.y, l.x + l.width, l.y + h, 200);
    for (size_t i = 0; i < m->items.size(); ++i) {
      const int iy = l.y + int(i) * kItemHeight;
      const bool hot = int(li) == p.hoverLevel && int(i) == p.hoverItem;
      if (hot) fillRect(rgba, width, height, l.x, iy, l.x + l.width, iy + kItemHeight, 90);
      const std::string label = m->items[i].label + (m->items[i].subMenu ? "  >" : "");
      drawText(rgba, width, height, l.x + kPadX, iy + 13, label, hot ? 255 : 0);
    }
  }
}

}  // namespace gl_compat::glut

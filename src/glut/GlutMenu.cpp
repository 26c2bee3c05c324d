// src/glut/GlutMenu.cpp — GLUT menus: creation, entries, submenus, attachment to mouse buttons,
// and selection. How a menu is reached: headless, by the scripted event "menu:VALUE" or
// "menu:MENU,VALUE" (GlutHeadless.cpp); in a window, by the attached button, which opens the
// popup drawn into the frame (GlutX11.cpp; README.md in this folder).
#include "GlutState.h"

namespace gl_compat::glut {

Menu* findMenu(int id) {
  auto it = state().menus.find(id);
  return it == state().menus.end() ? nullptr : it->second.get();
}

int attachedMenu(const Window& w, int button) {
  if (button < 0 || button > 2) return 0;
  return findMenu(w.menu[button]) ? w.menu[button] : 0;
}

void selectMenuValue(int menuId, int value) {
  State& s = state();
  Menu* m = findMenu(menuId);
  if (!m || !m->callback) return;
  const int savedMenu = s.currentMenu;
  s.currentMenu = menuId;  // glutGetMenu inside the callback names the menu chosen from
  if (s.menuState) s.menuState(GLUT_MENU_NOT_IN_USE);
  if (s.menuStatus) s.menuStatus(GLUT_MENU_NOT_IN_USE, s.mouseX, s.mouseY);
  m->callback(value);
  if (findMenu(savedMenu)) s.currentMenu = savedMenu;
}

}  // namespace gl_compat::glut

using namespace gl_compat::glut;

static Menu* current() { return findMenu(state().currentMenu); }

// GLUT numbers items from 1.
static MenuItem* item(int number) {
  Menu* m = current();
  if (!m || number < 1 || size_t(number) > m->items.size()) return nullptr;
  return &m->items[size_t(number - 1)];
}

extern "C" {

FGAPI int FGAPIENTRY glutCreateMenu(void (*callback)(int)) {
  State& s = state();
  auto m = std::make_unique<Menu>();
  m->id = s.nextMenuId++;
  m->callback = callback;
  const int id = m->id;
  s.menus[id] = std::move(m);
  s.currentMenu = id;
  return id;
}

FGAPI void FGAPIENTRY glutDestroyMenu(int menu) {
  State& s = state();
  if (!findMenu(menu)) return;
  for (auto& [id, w] : s.windows)
    for (int& b : w->menu)
      if (b == menu) b = 0;
  s.menus.erase(menu);
  if (s.currentMenu == menu) s.currentMenu = 0;
}

FGAPI int FGAPIENTRY glutGetMenu(void) { return current() ? state().currentMenu : 0; }

FGAPI void FGAPIENTRY glutSetMenu(int menu) {
  if (findMenu(menu)) state().currentMenu = menu;
}

FGAPI void FGAPIENTRY glutAddMenuEntry(const char* label, int value) {
  if (Menu* m = current()) m->items.push_back({label ? label : "", value, false});
}

FGAPI void FGAPIENTRY glutAddSubMenu(const char* label, int subMenu) {
  Menu* m = current();
  if (m && findMenu(subMenu)) m->items.push_back({label ? label : "", subMenu, true});
}

FGAPI void FGAPIENTRY glutChangeToMenuEntry(int number, const char* label, int value) {
  if (MenuItem* i = item(number)) *i = {label ? label : "", value, false};
}

FGAPI void FGAPIENTRY glutChangeToSubMenu(int number, const char* label, int subMenu) {
  if (MenuItem* i = item(number); i && findMenu(subMenu)) *i = {label ? label : "", subMenu, true};
}

FGAPI void FGAPIENTRY glutRemoveMenuItem(int number) {
  Menu* m = current();
  if (m && item(number)) m->items.erase(m->items.begin() + (number - 1));
}

FGAPI void FGAPIENTRY glutAttachMenu(int button) {
  Window* w = currentWindow();
  if (w && current() && button >= 0 && button <= 2) w->menu[button] = state().currentMenu;
}

FGAPI void FGAPIENTRY glutDetachMenu(int button) {
  Window* w = currentWindow();
  if (w && button >= 0 && button <= 2) w->menu[button] = 0;
}

FGAPI void* FGAPIENTRY glutGetMenuData(void) {
  Menu* m = current();
  return m ? m->userData : nullptr;
}
FGAPI void FGAPIENTRY glutSetMenuData(void* data) {
  if (Menu* m = current()) m->userData = data;
}
FGAPI void FGAPIENTRY glutSetMenuFont(int menu, void* font) { (void)menu, (void)font; }

}  // extern "C"

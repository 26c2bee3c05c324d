// conformance/cases/lines_wide_stipple.cpp — wide aliased lines (width rounded half away from
// zero, square ends across the minor axis: /work/briefs/lines_points_findings.md §2) and line
// stipple (§4: the pattern restarts per GL_LINES segment and per strip, advances by ceil(length)
// per segment, and survives into the next draw when a strip's first segment is clipped away).
#include <cmath>

#include "CaseUtil.h"

CONF_CASE(lines_wide_widths, "lines primitives", 96, 96) {
  conf::pixelOrtho(96, 96);
  const float widths[] = {1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 3.5f, 4.49f, 5.5f, 0.5f, 300.0f};
  for (int i = 0; i < 9; ++i) {
    glLineWidth(widths[i]);
    const float y = 4.5f + float(i) * 7.0f + (i & 1 ? 0.5f : 0.0f);
    glBegin(GL_LINES);
    glColor3f(1, float(i) / 8.0f, 0);
    glVertex2f(3.5f, y);
    glColor3f(0, float(i) / 8.0f, 1);
    glVertex2f(40.25f, y + float(i) * 0.6f);
    glColor3f(0.5f, 1, 0.5f);
    glVertex2f(50.5f + float(i) * 5.0f, 3.0f);  // y-major
    glColor3f(1, 1, 1);
    glVertex2f(47.75f + float(i) * 4.6f, 60.0f);
    glEnd();
  }
  glLineWidth(3.0f);
  glBegin(GL_LINE_LOOP);  // 45° sides
  glColor3f(0.9f, 0.3f, 0.6f);
  glVertex2f(20.0f, 70.0f);
  glVertex2f(36.0f, 86.0f);
  glVertex2f(20.0f, 94.0f);
  glVertex2f(6.0f, 80.0f);
  glEnd();
  glLineWidth(300.0f);  // clamped to 255
  glBegin(GL_LINES);
  glColor3f(0.2f, 0.4f, 0.2f);
  glVertex2f(60.5f, 80.5f);
  glVertex2f(61.5f, 80.5f);
  glEnd();
  GLfloat w;
  glGetFloatv(GL_LINE_WIDTH, &w);
  conf::record("line_width", w);
}

CONF_CASE(lines_stipple_patterns, "lines stipple", 96, 64) {
  conf::pixelOrtho(96, 64);
  glEnable(GL_LINE_STIPPLE);
  const GLushort patterns[] = {0x00FF, 0x0F0F, 0xAAAA, 0x1C47, 0xFFFE, 0x8001};
  const int factors[] = {1, 2, 3, 1, 5, 256};
  for (int i = 0; i < 6; ++i) {
    glLineStipple(factors[i], patterns[i]);
    const float y = 3.5f + float(i) * 5.0f;
    glBegin(GL_LINES);  // each segment restarts the pattern
    glColor3f(1, 1, 0);
    glVertex2f(2.5f, y);
    glVertex2f(40.75f, y + 1.5f);
    glVertex2f(44.5f, y);
    glColor3f(0, 1, 1);
    glVertex2f(92.5f, y + 3.0f);
    glEnd();
  }
  glLineStipple(2, 0x33F1);
  glShadeModel(GL_FLAT);
  glBegin(GL_LINE_STRIP);  // the counter runs along the strip by ceil(length) per segment
  glColor3f(1, 0, 0);
  glVertex2f(2.5f, 40.5f);
  glColor3f(0, 1, 0);
  glVertex2f(6.75f, 40.5f);
  glColor3f(0, 0, 1);
  glVertex2f(12.0f, 48.25f);
  glColor3f(1, 1, 1);
  glVertex2f(30.5f, 44.5f);
  glColor3f(1, 0, 1);
  glVertex2f(60.3f, 55.1f);
  glEnd();
  glShadeModel(GL_SMOOTH);
  glLineWidth(3.0f);
  glBegin(GL_LINE_LOOP);
  glColor3f(1, 0.5f, 0);
  glVertex2f(64.5f, 36.5f);
  glColor3f(0, 0.5f, 1);
  glVertex2f(92.5f, 40.5f);
  glColor3f(0.5f, 1, 0);
  glVertex2f(80.5f, 61.5f);
  glEnd();
  // A strip whose first segment is clipped away continues the previous counter.
  glLineWidth(1.0f);
  glLineStipple(1, 0x0F0F);
  glBegin(GL_LINE_STRIP);
  glColor3f(0.7f, 0.7f, 1);
  glVertex2f(-20.0f, 60.5f);
  glVertex2f(-5.0f, 61.5f);
  glVertex2f(40.5f, 60.5f);
  glEnd();
  GLint rep, pat;
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &rep);
  glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &pat);
  conf::record("repeat", rep);
  conf::record("pattern", pat);
  glLineStipple(0, 0x1234);
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &rep);
  conf::record("repeat_clamped_low", rep);
  glLineStipple(1000, 0x1234);
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &rep);
  conf::record("repeat_clamped_high", rep);
}

// Stipple under perspective and clipping: pieces are cut in window space after clipping.
CONF_CASE(lines_stipple_clipped, "lines stipple clip", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 6);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(3, 0x3F07);
  glBegin(GL_LINES);
  for (int i = 0; i < 10; ++i) {
    const float a = float(i) * 0.628f;
    glColor3f(1, 0.5f + 0.5f * std::cos(a), 0);
    glVertex3f(0.2f * std::cos(a), 0.2f * std::sin(a), -1.5f);
    glColor3f(0, 0.5f + 0.5f * std::sin(a), 1);
    glVertex3f(4.0f * std::cos(a), 4.0f * std::sin(a), -3.0f);
  }
  glEnd();
}

// GL_LINE_SMOOTH (findings §5): the aaline rectangle, coverage in alpha; widths 0.5 to 5.5,
// blended and not, smooth and flat colours, short lines.
CONF_CASE(lines_smooth_widths, "lines primitives blend", 96, 64) {
  conf::pixelOrtho(96, 64);
  glEnable(GL_LINE_SMOOTH);
  const float widths[] = {0.5f, 1.0f, 1.5f, 2.0f, 3.0f, 5.5f};
  for (int pass = 0; pass < 2; ++pass) {
    if (pass) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glShadeModel(GL_FLAT);
    }
    for (int i = 0; i < 6; ++i) {
      glLineWidth(widths[i]);
      const float y = 4.5f + float(i) * 5.0f + float(pass) * 32.0f;
      glBegin(GL_LINES);
      glColor4f(1, 0.2f, 0.1f, 1);
      glVertex2f(3.5f, y);
      glColor4f(0.1f, 0.8f, 1, 0.8f);
      glVertex2f(44.0f, y + 2.3f);
      glColor4f(1, 1, 0.3f, 1);
      glVertex2f(50.0f + float(i) * 7.0f, 2.0f + float(pass) * 32.0f);
      glColor4f(0.3f, 1, 0.3f, 1);
      glVertex2f(54.5f + float(i) * 6.0f, 29.0f + float(pass) * 32.0f);
      glVertex2f(90.2f, y);  // short
      glVertex2f(91.0f, y + 0.6f);
      glEnd();
    }
  }
}

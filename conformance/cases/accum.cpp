// conformance/cases/accum.cpp — the accumulation buffer (GL 1.5 §4.2.4): motion blur (ACCUM
// of several frames with weights), jittered anti-aliasing (sub-pixel shifted projections,
// LOAD then ACCUM), the operations ADD, MULT and RETURN with values above 1 and below 0, the
// colour mask and scissor box applied to the operations, a textured scene, and the state and
// errors. The tag "accum" gives these cases a 16-bit accumulation buffer (Case.h).
#include <cmath>

#include "CaseUtil.h"
#include "LightUtil.h"
#include "TexgenUtil.h"

namespace {

void clearAccum(float r, float g, float b, float a) {
  glClearAccum(r, g, b, a);
  glClear(GL_ACCUM_BUFFER_BIT);
}

void clearColor(float r, float g, float b, float a) {
  glClearColor(r, g, b, a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// A smooth-shaded triangle, translucent alpha, at offset (dx, dy) in pixels.
void triangle(float dx, float dy) {
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0.2f, 0.1f, 0.9f), glVertex2f(6 + dx, 8 + dy);
  glColor4f(0.1f, 1, 0.3f, 0.6f), glVertex2f(40 + dx, 14 + dy);
  glColor4f(0.2f, 0.3f, 1, 0.3f), glVertex2f(18 + dx, 44 + dy);
  glEnd();
}

}  // namespace

// Motion blur: eight frames of a moving triangle, each accumulated with weight 1/8.
CONF_CASE(accum_motion_blur, "accum", 64, 64) {
  conf::pixelOrtho(64, 64);
  clearAccum(0, 0, 0, 0);
  for (int i = 0; i < 8; ++i) {
    clearColor(0.05f, 0.05f, 0.1f, 1);
    triangle(2.5f * float(i), 1.25f * float(i));
    glAccum(GL_ACCUM, 1.0f / 8);
  }
  glAccum(GL_RETURN, 1.0f);
}

// Motion blur with decaying weights (the newest frame strongest) and a RETURN of 1.25.
CONF_CASE(accum_motion_trail, "accum", 64, 64) {
  conf::pixelOrtho(64, 64);
  clearAccum(0.1f, 0, 0.05f, 0);
  float w = 0.04f;
  for (int i = 0; i < 6; ++i, w *= 1.6f) {
    clearColor(0, 0, 0, 0);
    triangle(3.0f * float(i), -0.5f * float(i) + 4);
    glAccum(GL_MULT, 0.85f);
    glAccum(GL_ACCUM, w);
  }
  glAccum(GL_RETURN, 1.25f);
}

// Jittered anti-aliasing: a lit sphere and a rotated square drawn with the projection shifted by
// eight sub-pixel offsets (LOAD the first, ACCUM the rest), returned with weight 1/8.
CONF_CASE(accum_jitter_antialias, "accum lighting", 64, 64) {
  static const float jitter[8][2] = {{-0.334f, 0.167f}, {0.167f, -0.334f}, {0.4f, 0.3f},   {-0.1f, -0.45f},
                                     {0.3f, -0.05f},   {-0.42f, -0.2f},   {0.05f, 0.45f}, {-0.2f, 0.05f}};
  for (int i = 0; i < 8; ++i) {
    clearColor(0.2f, 0.2f, 0.25f, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    // Shift by jitter pixels: 2/64 of NDC per pixel, before the frustum.
    glTranslatef(jitter[i][0] * 2 / 64, jitter[i][1] * 2 / 64, 0);
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf::light::lightv(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1, 0);
    conf::light::materialv(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.2f, 1);
    glPushMatrix();
    glTranslatef(0.5f, 0.2f, -4);
    conf::light::sphere(1.0f, 16, 12);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glTranslatef(-1.2f, -0.6f, -4);
    glRotatef(27, 0, 0, 1);
    glColor3f(0.9f, 0.9f, 0.2f);
    glBegin(GL_QUADS);
    glVertex2f(-0.6f, -0.6f), glVertex2f(0.6f, -0.6f), glVertex2f(0.6f, 0.6f), glVertex2f(-0.6f, 0.6f);
    glEnd();
    glAccum(i == 0 ? GL_LOAD : GL_ACCUM, 1.0f / 8);
  }
  glAccum(GL_RETURN, 1.0f);
}

// ADD and MULT on a loaded image, a RETURN above 1 that saturates, and a negative LOAD returned
// with a negative value (two negatives give the image back).
CONF_CASE(accum_add_mult_return, "accum", 64, 64) {
  conf::pixelOrtho(64, 64);
  clearColor(0.3f, 0.5f, 0.7f, 0.9f);
  triangle(10, 6);
  glAccum(GL_LOAD, 0.9f);
  glAccum(GL_ADD, -0.12f);
  glAccum(GL_MULT, 1.3f);
  glAccum(GL_ADD, 0.05f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 32, 64);
  glAccum(GL_RETURN, 1.8f);  // left half: saturating
  glScissor(32, 0, 32, 64);
  glAccum(GL_RETURN, 0.6f);  // right half: dimmed
  glScissor(0, 0, 64, 20);
  clearColor(0.8f, 0.1f, 0.4f, 0.5f);  // bottom band: a negative round trip
  glAccum(GL_LOAD, -0.75f);
  glAccum(GL_RETURN, -1.0f / 0.75f);
  glDisable(GL_SCISSOR_TEST);
}

// The colour mask applies to RETURN; the scissor box to LOAD, ACCUM and the accumulation clear.
CONF_CASE(accum_mask_scissor, "accum", 64, 64) {
  conf::pixelOrtho(64, 64);
  clearAccum(0.5f, 0.25f, -0.5f, 1);
  glEnable(GL_SCISSOR_TEST);
  glScissor(8, 8, 40, 40);
  clearAccum(0, 0.6f, 0.3f, 0.2f);  // only inside the box
  clearColor(0.9f, 0.9f, 0.9f, 0.9f);
  glScissor(20, 0, 44, 30);
  glAccum(GL_ACCUM, 0.3f);          // only inside the second box
  glDisable(GL_SCISSOR_TEST);
  clearColor(0, 0, 0, 0);
  triangle(12, 10);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glAccum(GL_RETURN, 1.0f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// A textured, mipmapped quad blurred along a diagonal with four weighted samples.
CONF_CASE(accum_textured_blur, "accum", 64, 64) {
  conf::pixelOrtho(64, 64);
  conf::texgenTexture2D(GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  clearAccum(0, 0, 0, 0);
  const float weight[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  for (int i = 0; i < 4; ++i) {
    clearColor(0, 0, 0, 0);
    const float d = 1.5f * float(i);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 0), glVertex2f(8 + d, 6 + d);
    glTexCoord2f(2, 0), glVertex2f(52 + d, 10 + d);
    glTexCoord2f(2, 2), glVertex2f(48 + d, 54 + d);
    glTexCoord2f(0, 2), glVertex2f(4 + d, 50 + d);
    glEnd();
    glAccum(GL_ACCUM, weight[i]);
  }
  glAccum(GL_RETURN, 1.0f);
}

// State and errors: the clear value is clamped when set; bits; a bad op is INVALID_ENUM and
// changes nothing; glAccum inside glBegin/glEnd is INVALID_OPERATION; glClearAccum too.
CONF_CASE(accum_state_errors, "accum state", 8, 8) {
  GLint bits[4];
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits[0]);
  glGetIntegerv(GL_ACCUM_GREEN_BITS, &bits[1]);
  glGetIntegerv(GL_ACCUM_BLUE_BITS, &bits[2]);
  glGetIntegerv(GL_ACCUM_ALPHA_BITS, &bits[3]);
  conf::record("accum_red_bits", bits[0]);
  conf::record("accum_alpha_bits", bits[3]);
  glClearAccum(2.0f, -3.0f, 0.25f, -0.5f);
  float v[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
  for (int i = 0; i < 4; ++i) {
    const char* key[4] = {"clear_r", "clear_g", "clear_b", "clear_a"};
    conf::record(key[i], v[i]);
  }
  conf::record("err_before", glGetError());
  glAccum(0x1234, 1.0f);
  conf::record("err_bad_op", glGetError());
  glBegin(GL_TRIANGLES);
  glAccum(GL_LOAD, 1.0f);
  glEnd();
  conf::record("err_in_begin", glGetError());
  glBegin(GL_TRIANGLES);
  glClearAccum(0, 0, 0, 0);
  glEnd();
  conf::record("err_clear_in_begin", glGetError());
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
  conf::record("clear_r_after", v[0]);
  // The image: the clamped clear value returned.
  glClear(GL_ACCUM_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
}

// conformance/cases/tex_sampling_util.h — helpers of the sampler cases (tex_sampling*.cpp): texel
// patterns generated in code, mip chains with per-level tints, textured quads with given
// corner coordinates. Plain GL 1.x, compiled into both programs.
#pragma once
#include <cstddef>
#include <vector>

#include "CaseUtil.h"

namespace texs {

// A byte pattern with gradients (so LINEAR's weights show), a 2x2-texel checker in blue (so
// wrap seams and mip levels show) and a per-level tint; alpha varies too.
inline unsigned char patternByte(int x, int y, int c, int w, int h, int level) {
  const int xs = w > 1 ? (x * 200) / (w - 1) : 100, ys = h > 1 ? (y * 200) / (h - 1) : 100;
  switch (c) {
    case 0: return (unsigned char)(30 + xs);
    case 1: return (unsigned char)(30 + ((ys + level * 70) % 200));
    case 2: return (unsigned char)((((x >> 1) + (y >> 1)) & 1) ? 230 - level * 25 : 20 + level * 30);
    default: return (unsigned char)(250 - ((xs + ys) * 3) / 8 - level * 9);
  }
}

inline std::vector<unsigned char> pattern(int w, int h, int level) {
  std::vector<unsigned char> px(std::size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) px[(std::size_t(y) * w + x) * 4 + c] = patternByte(x, y, c, w, h, level);
  return px;
}

// Uploads level 0..last of a w x h 2D texture of `internalFormat`, each level its own pattern
// (so the levels differ as much as real content does, not more), halving to 1x1. Returns the
// number of levels.
inline int uploadChain(GLenum internalFormat, int w, int h, bool allLevels = true) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  int level = 0;
  for (;;) {
    std::vector<unsigned char> px = pattern(w, h, level);
    glTexImage2D(GL_TEXTURE_2D, level, GLint(internalFormat), w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    ++level;
    if (!allLevels || (w == 1 && h == 1)) break;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
  }
  return level;
}

// A solid-colour level (for level-identification cases).
inline void uploadSolid(int level, int w, int h, const unsigned char (&rgba)[4], GLenum internalFormat = GL_RGBA) {
  std::vector<unsigned char> px(std::size_t(w) * h * 4);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = rgba[i % 4];
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, level, GLint(internalFormat), w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
}

inline void filters(GLenum minF, GLenum magF) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minF));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(magF));
}

inline void wraps(GLenum s, GLenum t, GLenum target = GL_TEXTURE_2D) {
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GLint(s));
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GLint(t));
}

// An axis-aligned quad (x0, y0)-(x1, y1) whose corners carry s0..s1 and t0..t1: constant
// derivatives, so λ is the same in every quad of pixels.
inline void quadST(float x0, float y0, float x1, float y1, float s0, float s1, float t0, float t1) {
  glBegin(GL_QUADS);
  glTexCoord2f(s0, t0); glVertex2f(x0, y0);
  glTexCoord2f(s1, t0); glVertex2f(x1, y0);
  glTexCoord2f(s1, t1); glVertex2f(x1, y1);
  glTexCoord2f(s0, t1); glVertex2f(x0, y1);
  glEnd();
}

// The same with r at the four corners (depth comparison).
inline void quadSTR(float x0, float y0, float x1, float y1, float s0, float s1, float t0, float t1,
                    const float (&r)[4]) {
  glBegin(GL_QUADS);
  glTexCoord3f(s0, t0, r[0]); glVertex2f(x0, y0);
  glTexCoord3f(s1, t0, r[1]); glVertex2f(x1, y0);
  glTexCoord3f(s1, t1, r[2]); glVertex2f(x1, y1);
  glTexCoord3f(s0, t1, r[3]); glVertex2f(x0, y1);
  glEnd();
}

// A ground plane: y = 0 from z = -1 to z = -far, x in [-w, w], under a perspective view from
// height 1, texture coordinates repeating `reps` times along the plane.
inline void groundPlane(int vw, int vh, float reps, float far = 40.0f, float w = 6.0f) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6 * vh / vw, 0.6 * vh / vw, 1.0, 100.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -1.0f, 0.0f);
  glRotatef(12.0f, 1, 0, 0);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0); glVertex3f(-w, 0, -1);
  glTexCoord2f(reps, 0); glVertex3f(w, 0, -1);
  glTexCoord2f(reps, reps * far / (2 * w)); glVertex3f(w, 0, -far);
  glTexCoord2f(0, reps * far / (2 * w)); glVertex3f(-w, 0, -far);
  glEnd();
}

}  // namespace texs

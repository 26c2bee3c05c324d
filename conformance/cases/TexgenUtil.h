// conformance/cases/TexgenUtil.h — the textures the texgen case files share: a 16x16 2D image
// and an 8x8x8 3D image whose texels all differ from their neighbours in every channel, sampled
// LINEAR from one level with REPLACE, so the generated coordinates are what a case compares.
#pragma once
#include "Case.h"

namespace conf {

inline void texgenTexelColor(int x, int y, unsigned char* p) {
  p[0] = (unsigned char)(x * 16 + 8);
  p[1] = (unsigned char)(y * 16 + 8);
  p[2] = (unsigned char)(((x ^ y) & 1) ? 220 : 50);
  p[3] = 255;
}

inline void texgenTexture2D(GLenum wrap) {
  static unsigned char img[16 * 16 * 4];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) texgenTexelColor(x, y, &img[(y * 16 + x) * 4]);
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wrap));
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

inline void texgenTexture3D(GLenum wrap) {
  static unsigned char img[8 * 8 * 8 * 4];
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        unsigned char* p = &img[((z * 8 + y) * 8 + x) * 4];
        p[0] = (unsigned char)(x * 32 + 16);
        p[1] = (unsigned char)(y * 32 + 16);
        p[2] = (unsigned char)(z * 32 + 16);
        p[3] = 255;
      }
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_3D, t);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GLint(wrap));
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GLint(wrap));
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GLint(wrap));
  glEnable(GL_TEXTURE_3D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

}  // namespace conf

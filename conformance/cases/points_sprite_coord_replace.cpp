// conformance/cases/points_sprite_coord_replace.cpp — point sprites with GL_COORD_REPLACE_ARB set by
// glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE) (ARB_point_sprite): the texture
// coordinates run over each sprite instead of the vertex's, on the unit where it is set; the
// value reads back with glGetTexEnviv. Unit 0 replaces, so each sprite shows the whole texture.
#include "CaseUtil.h"

#include <GL/glext.h>

CONF_CASE(points_sprite_coord_replace, "points", 96, 48) {
  conf::pixelOrtho(96, 48);
  static GLubyte tex[8 * 8 * 4];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 4; ++c) tex[(y * 8 + x) * 4 + c] = conf::hashedTexelByte(x, y, 0, c, 7);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_POINT_SPRITE_ARB);
  glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
  GLint v = 0;
  glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
  conf::record("coord_replace", v);
  glPointSize(16);
  glBegin(GL_POINTS);
  glTexCoord2f(0.5f, 0.5f);
  glVertex2f(12.5f, 24.5f);
  glVertex2f(40.25f, 20.75f);
  glEnd();
  glPointSize(9);
  glBegin(GL_POINTS);
  glVertex2f(70.5f, 30.5f);
  glEnd();
  glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_FALSE);  // back to the vertex's coordinates
  glBegin(GL_POINTS);
  glTexCoord2f(0.3f, 0.6f);
  glVertex2f(85.5f, 12.5f);
  glEnd();
  glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, 7);  // not a boolean
  conf::record("bad_value_error", glGetError());
  glDisable(GL_POINT_SPRITE_ARB);
}

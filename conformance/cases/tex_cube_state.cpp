// conformance/cases/tex_cube_state.cpp — cube completeness, target priority, and the cube-map
// errors and queries (tag cube-map). GL 1.5 §3.8.10: a cube map is cube complete when its six
// base-level faces are square, of one size and one internal format (and, with a mipmap filter,
// every face mipmap complete); an incomplete texture disables the unit (SPEC_NOTES 2).
// §3.8.15: with several targets enabled on a unit, CUBE_MAP > 3D > 2D > 1D. §3.8.1: a face target
// with width != height is INVALID_VALUE; GL_TEXTURE_CUBE_MAP itself is not an image target.
// The reference's answers are recorded (values compare exactly) or drawn.
#include <vector>

#include "CubeUtil.h"
#include "TexgenUtil.h"

namespace {

// A cube object of six n x n faces (faceImage, NEAREST) with face `odd` given `oddSize` and
// `oddFormat` instead (oddSize 0: the face is left undefined).
GLuint cubeWithOddFace(int n, int odd, int oddSize, GLenum oddFormat) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < 6; ++f) {
    const int s = f == odd ? oddSize : n;
    if (s == 0) continue;
    const std::vector<unsigned char> px = cube::faceImage(f, s);
    glTexImage2D(cube::faceTarget(f), 0, GLint(f == odd ? oddFormat : GL_RGBA), s, s, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, px.data());
  }
  cube::filters(GL_NEAREST, GL_NEAREST);
  cube::wraps(GL_CLAMP_TO_EDGE);
  return t;
}

void rgba8(const unsigned char (&c)[4]) { glColor4ub(c[0], c[1], c[2], c[3]); }

// A 1D and a 3D texture for the priority tiles, solid-ish and unlike any cube face.
void texture1D() {
  unsigned char px[8 * 4];
  for (int i = 0; i < 8; ++i) px[i * 4] = 255, px[i * 4 + 1] = (unsigned char)(i * 30), px[i * 4 + 2] = 0, px[i * 4 + 3] = 255;
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_1D, t);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

}  // namespace

// Six tiles (face grid layout, each tile the face f of its own object), REPLACE, the primary
// colour blue-grey: 0 complete; 1 −Y undefined; 2 +Z 4x4 among 8x8; 3 +X RGB among RGBA;
// 4 LINEAR_MIPMAP_LINEAR with full chains except level 2 of −X missing; 5 NEAREST with only
// level 0 on all faces and a stray level 1 of the wrong size on +Y (unused: complete).
CONF_CASE(tex_cube_incomplete, "cube-map", 192, 128) {
  conf::pixelOrtho(192, 128);
  cube::replaceEnv();
  const unsigned char primary[4] = {90, 120, 160, 255};
  rgba8(primary);
  GLuint t[6];
  t[0] = cubeWithOddFace(8, -1, 0, GL_RGBA);
  t[1] = cubeWithOddFace(8, 3, 0, GL_RGBA);
  t[2] = cubeWithOddFace(8, 4, 4, GL_RGBA);
  t[3] = cubeWithOddFace(8, 0, 8, GL_RGB);
  glGenTextures(1, &t[4]);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t[4]);
  for (int f = 0; f < 6; ++f)
    for (int lv = 0, s = 8; s >= 1; ++lv, s /= 2) {
      if (f == 1 && lv == 2) continue;  // −X lacks level 2
      std::vector<unsigned char> px(std::size_t(s) * s * 4);
      for (std::size_t i = 0; i < px.size(); i += 4) cube::levelColor(f, lv, &px[i]);
      glTexImage2D(cube::faceTarget(f), lv, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    }
  cube::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  t[5] = cubeWithOddFace(8, -1, 0, GL_RGBA);
  const std::vector<unsigned char> stray = cube::faceImage(2, 2);
  glTexImage2D(cube::faceTarget(2), 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, stray.data());
  for (int f = 0; f < 6; ++f) {
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[f]);
    cube::faceTile(f, float(f % 3) * 64, float(f / 3) * 64, 64, 1.3f);
  }
}

// Several targets enabled on unit 0, REPLACE, the directions of the face grid as (s, t, r) for
// every target: 0 2D + CUBE; 1 3D + CUBE; 2 1D + 2D + 3D + CUBE; 3 2D + an incomplete CUBE (a
// face missing: the spec disables the unit, the reference's image says what it does); 4 CUBE
// enabled then disabled, 2D on; 5 unit 1 with 2D + CUBE MODULATE over unit 0's 2D.
CONF_CASE(tex_cube_target_priority, "cube-map multitexture", 192, 128) {
  conf::pixelOrtho(192, 128);
  const unsigned char primary[4] = {200, 90, 60, 255};
  rgba8(primary);
  conf::texgenTexture2D(GL_REPEAT);
  GLuint tex2D = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, reinterpret_cast<GLint*>(&tex2D));
  conf::texgenTexture3D(GL_REPEAT);
  texture1D();
  const GLuint good = cube::patternedCube(8, GL_NEAREST);
  const GLuint missing = cubeWithOddFace(8, 2, 0, GL_RGBA);
  auto enable = [](bool t1, bool t2, bool t3, bool tc) {
    const GLenum targets[4] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
    const bool on[4] = {t1, t2, t3, tc};
    for (int i = 0; i < 4; ++i) {
      if (on[i]) glEnable(targets[i]);
      else glDisable(targets[i]);
    }
  };
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBindTexture(GL_TEXTURE_CUBE_MAP, good);
  enable(false, true, false, true);
  cube::faceTile(0, 0, 0, 64, 1.3f);
  enable(false, false, true, true);
  cube::faceTile(1, 64, 0, 64, 1.3f);
  enable(true, true, true, true);
  cube::faceTile(2, 128, 0, 64, 1.3f);
  glBindTexture(GL_TEXTURE_CUBE_MAP, missing);
  enable(false, true, false, true);
  cube::faceTile(3, 0, 64, 64, 1.3f);
  glBindTexture(GL_TEXTURE_CUBE_MAP, good);
  enable(false, true, false, true);
  glDisable(GL_TEXTURE_CUBE_MAP);
  cube::faceTile(4, 64, 64, 64, 1.3f);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, tex2D);
  glBindTexture(GL_TEXTURE_CUBE_MAP, good);
  enable(false, true, false, true);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE0);
  enable(false, true, false, false);
  glBegin(GL_QUADS);
  const float us[4] = {-1.28f, 1.32f, 1.32f, -1.28f}, vs[4] = {-1.29f, -1.29f, 1.31f, 1.31f};
  const float xs[4] = {128, 192, 192, 128}, ys[4] = {64, 64, 128, 128};
  for (int i = 0; i < 4; ++i) {
    // Face 5 (−Z): c = (0, 0, −1), a = x, b = y.
    glMultiTexCoord3f(GL_TEXTURE0, us[i], vs[i], -1);
    glMultiTexCoord3f(GL_TEXTURE1, us[i], vs[i], -1);
    glVertex2f(xs[i], ys[i]);
  }
  glEnd();
}

// Queries (draws nothing): the cube binding per unit, the maximum size, enables, the face level
// parameters after glTexImage2D and after gluBuild2DMipmaps on the face targets, the wrap and
// filter state of a cube object, the proxy, and glGetTexImage of a face.
CONF_CASE(tex_cube_state_queries, "cube-map state", 16, 16) {
  while (glGetError() != GL_NO_ERROR) {
  }
  GLint v = -1;
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &v);
  conf::record("max_cube_map_texture_size", v);
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
  conf::record("binding_default", v);
  GLuint t[3] = {0, 0, 0};
  glGenTextures(3, t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t[1]);
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
  conf::record("binding_is_t1", v == GLint(t[1]));
  glActiveTexture(GL_TEXTURE2);
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
  conf::record("binding_unit2", v);
  glEnable(GL_TEXTURE_CUBE_MAP);
  conf::record("enabled_unit2", glIsEnabled(GL_TEXTURE_CUBE_MAP));
  glActiveTexture(GL_TEXTURE0);
  conf::record("enabled_unit0", glIsEnabled(GL_TEXTURE_CUBE_MAP));
  GLint wrap[3];
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, &wrap[0]);
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, &wrap[1]);
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, &wrap[2]);
  conf::record("default_wrap_s", wrap[0]);
  conf::record("default_wrap_t", wrap[1]);
  conf::record("default_wrap_r", wrap[2]);
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &v);
  conf::record("default_min_filter", v);
  cube::wraps(GL_REPEAT);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, &v);
  conf::record("wrap_s_after_repeat", v);  // the state keeps REPEAT whatever sampling does
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, &v);
  conf::record("wrap_r_after_mirror", v);
  // Face levels.
  const std::vector<unsigned char> px = cube::faceImage(3, 8);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(cube::faceTarget(3), 0, GL_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  const GLenum pnames[5] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE,
                            GL_TEXTURE_ALPHA_SIZE};
  const char* keys[5] = {"ny_width", "ny_height", "ny_internal_format", "ny_red_size", "ny_alpha_size"};
  for (int k = 0; k < 5; ++k) {
    glGetTexLevelParameteriv(cube::faceTarget(3), 0, pnames[k], &v);
    conf::record(keys[k], v);
  }
  glGetTexLevelParameteriv(cube::faceTarget(0), 0, GL_TEXTURE_WIDTH, &v);
  conf::record("px_width_undefined", v);
  glGetTexLevelParameteriv(cube::faceTarget(3), 1, GL_TEXTURE_WIDTH, &v);
  conf::record("ny_level1_width", v);
  // glGetTexImage of the face: the RGB texels come back with alpha 1.
  unsigned char back[8 * 8 * 4] = {};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(cube::faceTarget(3), 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  conf::record("getteximage_error", glGetError());
  long sum = 0;
  for (int i = 0; i < 8 * 8 * 4; ++i) sum += long(back[i]) * (i % 7 + 1);
  conf::record("getteximage_weighted_sum", double(sum));
  conf::record("getteximage_texel_5_3_r", back[(3 * 8 + 5) * 4]);
  conf::record("getteximage_texel_5_3_a", back[(3 * 8 + 5) * 4 + 3]);
  // gluBuild2DMipmaps on every face of another object: the chain's sizes.
  glBindTexture(GL_TEXTURE_CUBE_MAP, t[2]);
  int gluOk = 0;
  for (int f = 0; f < 6; ++f) {
    const std::vector<unsigned char> img = cube::faceImage(f, 16);
    gluOk += gluBuild2DMipmaps(cube::faceTarget(f), GL_RGBA, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img.data()) == 0;
  }
  conf::record("glu_build_ok_faces", gluOk);
  const char* lkeys[5] = {"glu_pz_width_l0", "glu_pz_width_l1", "glu_pz_width_l2", "glu_pz_width_l3", "glu_pz_width_l4"};
  for (int lv = 0; lv < 5; ++lv) {
    glGetTexLevelParameteriv(cube::faceTarget(4), lv, GL_TEXTURE_WIDTH, &v);
    conf::record(lkeys[lv], v);
  }
  glGetTexLevelParameteriv(cube::faceTarget(4), 5, GL_TEXTURE_WIDTH, &v);
  conf::record("glu_pz_width_l5", v);
  // The proxy: a fitting size reads back, one over the maximum reads back 0, with no error.
  glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  conf::record("proxy_64_error", glGetError());
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v);
  conf::record("proxy_64_width", v);
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
  conf::record("proxy_64_internal_format", v);
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &maxSize);
  glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, maxSize * 2, maxSize * 2, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               nullptr);
  conf::record("proxy_too_big_error", glGetError());
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v);
  conf::record("proxy_too_big_width", v);
  glDeleteTextures(3, t);
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
  conf::record("binding_after_delete", v);
}

// Errors: every call's glGetError recorded.
CONF_CASE(tex_cube_state_errors, "cube-map state", 16, 16) {
  while (glGetError() != GL_NO_ERROR) {
  }
  unsigned char px[8 * 8 * 4] = {};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint t[2] = {0, 0};
  GLint v = -7;
  glGenTextures(2, t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t[0]);
  glTexImage2D(cube::faceTarget(0), 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("face_non_square", glGetError());
  glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("teximage_cube_target", glGetError());
  glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  conf::record("proxy_non_square", glGetError());
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v);
  conf::record("proxy_non_square_width", v);
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_HEIGHT, &v);
  conf::record("proxy_non_square_height", v);
  glTexImage1D(cube::faceTarget(0), 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("teximage1d_face", glGetError());
  glTexImage3D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 8, 8, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("teximage3d_cube", glGetError());
  glTexSubImage2D(cube::faceTarget(1), 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("subimage_undefined_face", glGetError());
  glTexImage2D(cube::faceTarget(1), 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("face_ok", glGetError());
  glTexSubImage2D(cube::faceTarget(1), 0, 6, 0, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("subimage_outside", glGetError());
  glTexSubImage2D(GL_TEXTURE_CUBE_MAP, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("subimage_cube_target", glGetError());
  glCopyTexImage2D(cube::faceTarget(2), 0, GL_RGBA, 0, 0, 8, 4, 0);
  conf::record("copy_non_square", glGetError());
  glCopyTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 0, 0, 8, 8, 0);
  conf::record("copy_cube_target", glGetError());
  glTexParameteri(cube::faceTarget(0), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  conf::record("texparameter_face", glGetError());
  glBindTexture(cube::faceTarget(0), t[1]);
  conf::record("bind_face", glGetError());
  glEnable(cube::faceTarget(0));
  conf::record("enable_face", glGetError());
  v = -7;
  glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v);
  conf::record("levelparameter_cube_target", glGetError());
  conf::record("levelparameter_cube_target_value", v);
  glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("getteximage_cube_target", glGetError());
  glBindTexture(GL_TEXTURE_2D, t[1]);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t[1]);
  conf::record("bind_2d_object_as_cube", glGetError());
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
  conf::record("binding_after_bad_bind", v == GLint(t[0]));
  glTexImage2D(cube::faceTarget(5), 0, GL_RGBA, -2, -2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("face_negative_size", glGetError());
  glTexImage2D(cube::faceTarget(5), 0, GL_RGBA, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("face_border_2", glGetError());
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  conf::record("reflection_on_q", glGetError());
  glDeleteTextures(2, t);
}

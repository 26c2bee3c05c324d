// conformance/cases/tex_cube_envmap.cpp — environment mapping with cube maps (tags cube-map,
// texgen-reflection, texgen-normal): REFLECTION_MAP on S, T and R into a cube map on a
// tessellated sphere and torus (GL 1.5 §2.10.4: r = u − 2n(n·u) in eye space, SPEC_NOTES 1),
// NORMAL_MAP into a smooth "irradiance" cube for a diffuse lookup, under rotated modelviews and
// with the texture matrix that keeps the environment fixed in the world.
//
// Meshes are CubeUtil.h's (float, the same libm on both sides). No mesh is centred on the view
// axis: for a sphere there, the face-tie planes n_x = ±n_y (and r_x = ±r_y) contain the eye and
// project onto the window's diagonals through pixel centres, where the face depends on the last
// bit of the interpolated coordinate (measured: 11 pixels of one sphere flipped between faces).
#include <vector>

#include "CubeUtil.h"

namespace {

// The classic demo's view: the camera rotated by `deg` about (x, y, z) — the modelview carries
// the rotation, the texture matrix its inverse, so reflections stay put in the world while the
// object turns in front of them.
void worldFixedEnvironment(float deg, float x, float y, float z) {
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glRotatef(-deg, x, y, z);
  glMatrixMode(GL_MODELVIEW);
  glRotatef(deg, x, y, z);
}

// Level lv of every face: a hashed pattern of the level's own size (seed per level), so the
// level read and the texels read both show.
void patternedChain(int n) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < 6; ++f)
    for (int lv = 0, s = n; s >= 1; ++lv, s /= 2) {
      std::vector<unsigned char> px = cube::faceImage(f, s, unsigned(lv + 1));
      glTexImage2D(cube::faceTarget(f), lv, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    }
}

// A smooth 8x8 cube whose faces are lit as by a key light from +X+Y and a blue fill from −Z.
GLuint irradianceCube() {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const float key[3] = {0.7f, 0.6f, 0.2f}, fill[3] = {0.1f, -0.2f, -0.9f};
  for (int f = 0; f < 6; ++f) {
    unsigned char px[8 * 8 * 4];
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        // The direction of the texel centre by the face table, so the map is continuous across
        // the seams (up to the clamp within each face).
        float d[3], l = 0;
        cube::texelDirection(f, (float(x) + 0.5f) / 4 - 1, (float(y) + 0.5f) / 4 - 1, d);
        for (int j = 0; j < 3; ++j) l += d[j] * d[j];
        l = std::sqrt(l);
        float kd = 0, fd = 0;
        for (int j = 0; j < 3; ++j) kd += d[j] / l * key[j], fd += d[j] / l * fill[j];
        kd = kd < 0 ? 0 : kd, fd = fd < 0 ? 0 : fd;
        unsigned char* p = &px[(y * 8 + x) * 4];
        p[0] = (unsigned char)(60 + 190 * kd);
        p[1] = (unsigned char)(60 + 160 * kd + 40 * fd);
        p[2] = (unsigned char)(70 + 80 * kd + 100 * fd);
        p[3] = 255;
      }
    glTexImage2D(cube::faceTarget(f), 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  }
  cube::filters(GL_LINEAR, GL_LINEAR);
  cube::wraps(GL_CLAMP_TO_EDGE);
  return t;
}

}  // namespace

// The environment-mapping demo: a tessellated sphere reflecting a 16x16 patterned cube (LINEAR),
// the view rotated 35° with the environment held fixed by the texture matrix.
CONF_CASE(tex_cube_reflection_sphere, "cube-map texgen-reflection texture-matrix", 96, 96) {
  cube::camera();
  cube::replaceEnv();
  cube::patternedCube(16, GL_LINEAR);
  cube::genSTR(GL_REFLECTION_MAP);
  glTranslatef(0.17f, -0.11f, -3.5f);
  worldFixedEnvironment(35, 1, 0.4f, 0);
  cube::sphere(1.25f, 32, 20);
}

// A torus under a rotated modelview (no texture matrix: the reflection is an eye-space vector),
// NORMALIZE on under a non-uniform scale, a mipmapped patterned cube with LINEAR_MIPMAP_LINEAR:
// the reflection vector turns fast near the silhouettes, so λ varies over the surface.
CONF_CASE(tex_cube_reflection_torus_mipmap, "cube-map texgen-reflection mipmap normals", 96, 96) {
  cube::camera();
  cube::replaceEnv();
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t);
  patternedChain(32);
  cube::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  cube::wraps(GL_CLAMP_TO_EDGE);
  cube::genSTR(GL_REFLECTION_MAP);
  glEnable(GL_NORMALIZE);
  glTranslatef(-0.12f, 0.09f, -4);
  glRotatef(-58, 1, 0.3f, 0);
  glScalef(1.15f, 0.9f, 1.3f);
  cube::torus(1, 0.42f, 1, 32, 16);
}

// Reflection on a torus with NEAREST on 8x8 faces: every texel edge and face seam is a hard
// line, so a reflection vector or a face choice that differs shows at once.
CONF_CASE(tex_cube_reflection_torus_nearest, "cube-map texgen-reflection", 96, 96) {
  cube::camera();
  cube::replaceEnv();
  cube::patternedCube(8, GL_NEAREST);
  cube::genSTR(GL_REFLECTION_MAP);
  glTranslatef(0.13f, -0.06f, -4);
  worldFixedEnvironment(-40, 0.2f, 1, 0.5f);
  glRotatef(70, 1, 0, 0);
  cube::torus(1, 0.45f, 1, 28, 14);
}

// NORMAL_MAP into the irradiance cube, MODULATE with the sphere's colour: the diffuse lookup of
// image-based lighting; the object rotated (the normal map is in eye space, so the lighting
// stays with the camera).
CONF_CASE(tex_cube_normal_map_sphere, "cube-map texgen-normal", 96, 96) {
  cube::camera();
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  irradianceCube();
  cube::genSTR(GL_NORMAL_MAP);
  glColor4f(0.95f, 0.85f, 0.7f, 1);
  glTranslatef(-0.14f, 0.08f, -3.5f);
  glRotatef(50, 0.3f, 1, 0.2f);
  cube::sphere(1.25f, 28, 18);
}

// NORMAL_MAP on a torus with normals of length 0.6 and NORMALIZE off: the lookup direction is
// only scaled, which a cube map ignores. 8x8 patterned faces, NEAREST, texture matrix rotating
// the lookup.
CONF_CASE(tex_cube_normal_map_torus, "cube-map texgen-normal normals texture-matrix", 96, 96) {
  cube::camera();
  cube::replaceEnv();
  cube::patternedCube(8, GL_NEAREST);
  cube::genSTR(GL_NORMAL_MAP);
  glMatrixMode(GL_TEXTURE);
  glRotatef(25, 0, 0, 1);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.11f, 0.16f, -4);
  glRotatef(-45, 1, 0, 0.2f);
  cube::torus(1, 0.45f, 0.6f, 28, 14);
}

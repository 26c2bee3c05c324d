// conformance/cases/depth_probe.cpp — pins down, value by value, how the reference computes
// depth: each case draws sloped triangles with GL_ALWAYS, reads the depth buffer back as
// GL_UNSIGNED_INT and records the value at a lattice of covered pixels (conf::record, compared
// exactly). What they pin (measured on Mesa 22.3.6 llvmpipe; src/raster/Rasterizer.cpp):
//   - plane setup in float from the unsnapped vertices, in the order llvmpipe's setup receives
//     them: (v0, v1, v2) counter-clockwise, (v1, v0, v2) clockwise (GL terms);
//   - per-pixel evaluation fma(dzdy, y, fma(dzdx, x, z0)) at integer y-down pixel coordinates;
//   - z24 = round-half-even(z * 16777215) in float;
//   - the vertex stage: clip = M*v unfused, ((m0·x + m1·y) + m2·z) + m3·w, and window =
//     fma(ndc, scale, offset) for vertices the clipper did not make.
// A difference in any of these moves some recorded values by one unit.
#include <cstdio>
#include <vector>

#include "CaseUtil.h"

namespace {

// Records depth at every covered pixel (x, y) with x % step == 0 and y % step == 0 of the
// w x h window at (x0, y0), as "<prefix>x_y", and the number of covered pixels.
void recordDepth(const char* prefix, int x0, int y0, int w, int h, int step) {
  std::vector<GLuint> d(size_t(w) * size_t(h));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(x0, y0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d.data());
  int covered = 0;
  char key[64];
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const GLuint v = d[size_t(y) * size_t(w) + size_t(x)];
      if (v == 0xFFFFFFFFu) continue;  // cleared to 1.0, not drawn
      ++covered;
      if (x % step || y % step) continue;
      std::snprintf(key, sizeof key, "%s%d_%d", prefix, x, y);
      conf::record(key, double(v));
    }
  std::snprintf(key, sizeof key, "%scovered", prefix);
  conf::record(key, covered);
}

// Identity matrices: object coordinates are NDC. Non-dyadic coordinates so the planes' float
// arithmetic rounds.
const float kTri[3][3] = {{-0.83f, -0.71f, -0.62f}, {0.79f, -0.43f, 0.37f}, {0.11f, 0.87f, 0.83f}};

void triangle(const float (*v)[3], int a, int b, int c) {
  glBegin(GL_TRIANGLES);
  glColor3f(0.2f, 0.6f, 0.9f);
  glVertex3fv(v[a]);
  glVertex3fv(v[b]);
  glVertex3fv(v[c]);
  glEnd();
}

void depthAlways() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
}

}  // namespace

// Counter-clockwise: setup takes the vertices as given.
CONF_CASE(depth_probe_plane_ccw, "depth", 64, 64) {
  depthAlways();
  triangle(kTri, 0, 1, 2);
  recordDepth("z", 0, 0, 64, 64, 3);
}

// The same triangle clockwise: setup takes (v1, v0, v2).
CONF_CASE(depth_probe_plane_cw, "depth", 64, 64) {
  depthAlways();
  triangle(kTri, 0, 2, 1);
  recordDepth("z", 0, 0, 64, 64, 3);
}

// The three rotations of the same triangle, side by side through three viewports: the float
// setup depends on which vertex comes first, so the three depth images differ in the last bit.
CONF_CASE(depth_probe_plane_rotations, "depth", 96, 32) {
  depthAlways();
  for (int r = 0; r < 3; ++r) {
    glViewport(32 * r, 0, 32, 32);
    triangle(kTri, r, (r + 1) % 3, (r + 2) % 3);
  }
  const char* prefix[3] = {"r0_", "r1_", "r2_"};
  for (int r = 0; r < 3; ++r) recordDepth(prefix[r], 32 * r, 0, 32, 32, 2);
}

// A viewport whose scale is not a power of two (80 x 48: scale 40, 24), so the fused viewport
// transform rounds differently from a multiply then add.
CONF_CASE(depth_probe_viewport_fma, "depth", 80, 48) {
  depthAlways();
  triangle(kTri, 0, 1, 2);
  recordDepth("z", 0, 0, 80, 48, 3);
}

// Perspective and a rotated modelview: clip coordinates from the reference's
// matrix transform (unfused); 1/w varies, depth is still linear in window space.
CONF_CASE(depth_probe_perspective, "depth", 80, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.8, 0.8, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.1f, -0.05f, -3.3f);
  glRotatef(37, 0.8f, 0.45f, 0.1f);
  depthAlways();
  const float v[3][3] = {{-1.4f, -1.1f, 0.2f}, {1.45f, -0.9f, 0.8f}, {0.15f, 1.35f, -0.5f}};
  triangle(v, 0, 1, 2);
  recordDepth("z", 0, 0, 80, 64, 3);
}

// The MVP transform is not fused: vertices with exact components (1.5, -1.0, 0.0) under a
// rotation, where a fused x·m0 + y·m1 + z·m2 + w·m3 chain rounds differently in the clip
// coordinates, which moves most depth values of the triangle by one unit (probed: 474 of 648
// for the first scene, 27 of 550 for the second; the unfused left-to-right order misses none).
CONF_CASE(depth_probe_transform_unfused, "depth", 80, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.8, 0.8, 1, 10);
  const float v[3][3] = {{-1.5f, -1.2f, 0.0f}, {1.5f, -1.0f, 0.9f}, {0.2f, 1.3f, -0.4f}};
  depthAlways();
  for (int scene = 0; scene < 2; ++scene) {
    glClear(GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (scene == 0) {
      glTranslatef(0, 0, -3);
      glRotatef(40, 1, 0.5f, 0);
    } else {
      glTranslatef(0.1f, -0.05f, -3.3f);
      glRotatef(37, 0.8f, 0.45f, 0.1f);
    }
    triangle(v, 0, 1, 2);
    recordDepth(scene == 0 ? "a" : "b", 0, 0, 80, 64, 2);
  }
}

// conformance/cases/occlusion_query.cpp — occlusion queries (GL 1.5 §4.1.7): SAMPLES_PASSED
// counts fragments passing the stencil and depth tests, recorded and compared exactly, with the
// drawn scene as a picture; object state and errors.
#define GL_GLEXT_PROTOTYPES 1  // GL 1.5 entry points (glext.h) in both builds
#include "CaseUtil.h"

namespace {
void rect(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}
GLuint result(GLuint q) {
  GLuint v = 12345;
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &v);
  return v;
}
}  // namespace

// An occluder, then queries around quads partly behind it, one fully hidden, one with the
// colour mask off (still counted), one with a stencil test that rejects half.
CONF_CASE(occlusion_query_depth_counts, "occlusion-query depth", 48, 48) {
  conf::pixelOrtho(48, 48);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.5f, 0.5f, 0.5f);
  rect(10, 10, 30, 30, 0.5f);
  GLuint q[4];
  glGenQueries(4, q);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glColor3f(1, 0, 0);
  rect(0, 0, 20, 20, 0.0f);  // 400 - 100 hidden
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  rect(12, 12, 28, 28, -0.5f);  // fully hidden
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, q[2]);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  rect(30, 30, 46, 46, 0.0f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEndQuery(GL_SAMPLES_PASSED);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColor3f(0, 0, 1);
  rect(32, 0, 48, 8, 0.9f);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glBeginQuery(GL_SAMPLES_PASSED, q[3]);
  glColor3f(0, 1, 0);
  rect(32, 0, 48, 16, 0.8f);
  glEndQuery(GL_SAMPLES_PASSED);
  for (int i = 0; i < 4; ++i) {
    char k[16] = "samples_0";
    k[8] = char('0' + i);
    conf::record(k, result(q[i]));
  }
  GLuint avail = 0;
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT_AVAILABLE, &avail);
  conf::record("available", avail);
  conf::record("error", glGetError());
}

CONF_CASE(occlusion_query_state_errors, "occlusion-query state", 8, 8) {
  GLuint q[2];
  glGenQueries(2, q);
  conf::record("is_query_before_begin", glIsQuery(q[0]));
  GLint cur = -1;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  conf::record("current_none", cur);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  conf::record("current_active", cur == GLint(q[0]));
  conf::record("is_query_active", glIsQuery(q[0]));
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  conf::record("begin_while_active_error", glGetError());
  GLuint v = 0;
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &v);
  conf::record("result_of_active_error", glGetError());
  glEndQuery(GL_SAMPLES_PASSED);
  glEndQuery(GL_SAMPLES_PASSED);
  conf::record("end_inactive_error", glGetError());
  glBeginQuery(GL_SAMPLES_PASSED, 0);
  conf::record("begin_zero_error", glGetError());
  glBeginQuery(GL_TEXTURE_2D, q[1]);
  conf::record("bad_target_error", glGetError());
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &v);
  conf::record("empty_result", v);
  glDeleteQueries(2, q);
  conf::record("is_query_deleted", glIsQuery(q[0]));
  conf::record("final_error", glGetError());
}

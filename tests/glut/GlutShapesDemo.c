/* tests/glut/GlutShapesDemo.c — every glutSolid* shape, lit, in a 4×3 grid (teapot, sphere,
 * cone, torus, cube, dodecahedron, octahedron, tetrahedron, icosahedron, cylinder, sierpinski
 * sponge, rhombic dodecahedron), for ctest glut_dual_shapes: rendered headless by gl_compat and by the GLUT built
 * against Debian's OSMesa, the frames must agree. The teapot's front faces wind clockwise, so it
 * is drawn with glFrontFace(GL_CW) and back-face culling, as GLUT programs do. With the argument
 * "wire" (ctest glut_dual_wire_shapes) every glutWire* shape instead, drawn with lines. */
#include <GL/freeglut.h>

#include <string.h>

static int wire = 0;
#define SHAPE(name, ...) (wire ? glutWire##name(__VA_ARGS__) : glutSolid##name(__VA_ARGS__))

static void cell(int i) {
  glLoadIdentity();
  glTranslatef(-1.5f + (float)(i % 4), 1.0f - (float)(i / 4), 0.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
  glScalef(0.3f, 0.3f, 0.3f);
}

static void display(void) {
  static const GLfloat light[] = {1.0f, 2.0f, 3.0f, 0.0f};
  static const GLfloat diffuse[] = {0.9f, 0.7f, 0.3f, 1.0f};
  double offset[3] = {0, 0, 0};
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  cell(0);
  glFrontFace(GL_CW);
  glEnable(GL_CULL_FACE);
  SHAPE(Teapot, 1.2);
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  cell(1); SHAPE(Sphere, 1.0, 16, 12);
  cell(2); SHAPE(Cone, 0.9, 1.6, 14, 5);
  cell(3); SHAPE(Torus, 0.3, 0.8, 10, 18);
  cell(4); SHAPE(Cube, 1.4);
  cell(5); glScalef(0.6f, 0.6f, 0.6f); SHAPE(Dodecahedron);
  cell(6); SHAPE(Octahedron);
  cell(7); SHAPE(Tetrahedron);
  cell(8); SHAPE(Icosahedron);
  cell(9); SHAPE(Cylinder, 0.7, 1.4, 12, 3);
  cell(10); SHAPE(SierpinskiSponge, 2, offset, 1.0);
  cell(11); SHAPE(RhombicDodecahedron);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.0, 2.0, -1.5, 1.5, -3.0, 3.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  wire = argc > 1 && strcmp(argv[1], "wire") == 0;
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("glut shapes");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

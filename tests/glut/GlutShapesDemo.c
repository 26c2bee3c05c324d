/* tests/glut/GlutShapesDemo.c — every glutSolid* shape, lit, in a 4×3 grid (teapot, sphere,
 * cone, torus, cube, dodecahedron, octahedron, tetrahedron, icosahedron, cylinder, sierpinski
 * sponge, rhombic dodecahedron), for ctest glut_dual_shapes: rendered headless by gl_compat and by the GLUT built
 * against Debian's OSMesa, the frames must agree. The teapot's front faces wind clockwise, so it
 * is drawn with glFrontFace(GL_CW) and back-face culling, as GLUT programs do. */
#include <GL/freeglut.h>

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
  glutSolidTeapot(1.2);
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  cell(1); glutSolidSphere(1.0, 16, 12);
  cell(2); glutSolidCone(0.9, 1.6, 14, 5);
  cell(3); glutSolidTorus(0.3, 0.8, 10, 18);
  cell(4); glutSolidCube(1.4);
  cell(5); glScalef(0.6f, 0.6f, 0.6f); glutSolidDodecahedron();
  cell(6); glutSolidOctahedron();
  cell(7); glutSolidTetrahedron();
  cell(8); glutSolidIcosahedron();
  cell(9); glutSolidCylinder(0.7, 1.4, 12, 3);
  cell(10); glutSolidSierpinskiSponge(2, offset, 1.0);
  cell(11); glutSolidRhombicDodecahedron();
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
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("glut shapes");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

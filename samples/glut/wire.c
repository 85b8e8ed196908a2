/* Every freeglut wire shape: sphere, cone, cylinder, torus, cube, the five Platonic solids, the
 * rhombic dodecahedron, the Sierpinski sponge and the teaset, on a 4 x 4 grid under a
 * directional light and a local one with GL_NORMALIZE: lit lines. Drawn without the depth
 * test, as wireframes often are: edges shared by two faces are drawn twice, with the two
 * faces' normals, and under a depth test which of them shows would hang on the last bit of
 * the window's vertex transform. An ordinary GLUT program. */
#include <GL/freeglut.h>

static int cell;

static void next_cell(float scale, float r, float g, float b) {
  const GLfloat color[] = {r, g, b, 1.0f};
  const float x = -3.0f + 2.0f * (float)(cell % 4), y = 2.25f - 1.5f * (float)(cell / 4);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glRotatef(20.0f + 7.0f * (float)cell, 1.0f, 1.0f, 0.0f);
  glScalef(scale, scale, scale);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
  ++cell;
}

static void display(void) {
  static GLdouble origin[3] = {0.0, 0.0, 0.0};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -9.0f);
  cell = 0;
  glPushMatrix();
  next_cell(0.6f, 0.9f, 0.3f, 0.3f); glutWireSphere(1.0, 16, 12);
  next_cell(0.6f, 0.3f, 0.9f, 0.3f); glutWireCone(0.8, 1.4, 12, 4);
  next_cell(0.5f, 0.3f, 0.3f, 0.9f); glutWireCylinder(0.7, 1.2, 14, 3);
  next_cell(0.5f, 0.9f, 0.7f, 0.2f); glutWireTorus(0.3, 0.9, 10, 18);
  next_cell(0.6f, 0.7f, 0.2f, 0.9f); glutWireCube(1.2);
  next_cell(0.6f, 0.2f, 0.8f, 0.8f); glutWireTetrahedron();
  next_cell(0.6f, 0.8f, 0.5f, 0.5f); glutWireOctahedron();
  next_cell(0.35f, 0.5f, 0.8f, 0.5f); glutWireDodecahedron();
  next_cell(0.6f, 0.5f, 0.5f, 0.8f); glutWireIcosahedron();
  next_cell(0.6f, 0.8f, 0.8f, 0.4f); glutWireRhombicDodecahedron();
  next_cell(0.7f, 0.6f, 0.4f, 0.8f); glutWireSierpinskiSponge(2, origin, 1.0);
  next_cell(0.45f, 0.8f, 0.6f, 0.3f); glutWireTeapot(1.0);
  next_cell(0.45f, 0.4f, 0.7f, 0.9f); glutWireTeacup(1.0);
  next_cell(0.35f, 0.9f, 0.9f, 0.9f); glutWireTeaspoon(1.0);
  next_cell(0.4f, 0.9f, 0.4f, 0.6f); glutWireTeapot(0.8);
  next_cell(0.6f, 0.6f, 0.6f, 0.6f); glutWireSphere(0.6, 5, 3);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 2.5, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  static const GLfloat p0[] = {1.0f, 1.0f, 1.0f, 0.0f}, p1[] = {-3.0f, -2.0f, 2.0f, 1.0f};
  static const GLfloat c1[] = {0.6f, 0.5f, 0.4f, 1.0f}, white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("wire");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, p0);
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, c1);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

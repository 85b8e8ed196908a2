/* The Newell teaset in the classic teapots demo's manner: teapots, a teacup and a teaspoon in
 * different materials (brass, jade, ruby, pewter, ...), each at its own place and size, under a
 * white light and a dim blue one; freeglut's teaset winds clockwise, so the program sets
 * glFrontFace(GL_CW) around it and lights both sides. An ordinary GLUT program. */
#include <GL/freeglut.h>

static void material(const float* m) { /* ambient rgb, diffuse rgb, specular rgb, shininess */
  const GLfloat a[] = {m[0], m[1], m[2], 1.0f}, d[] = {m[3], m[4], m[5], 1.0f}, s[] = {m[6], m[7], m[8], 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m[9] * 128.0f);
}

static void display(void) {
  static const float brass[] = {0.33f, 0.22f, 0.03f, 0.78f, 0.57f, 0.11f, 0.99f, 0.94f, 0.81f, 0.22f};
  static const float jade[] = {0.14f, 0.22f, 0.16f, 0.54f, 0.89f, 0.63f, 0.32f, 0.32f, 0.32f, 0.1f};
  static const float ruby[] = {0.17f, 0.01f, 0.01f, 0.61f, 0.04f, 0.04f, 0.73f, 0.63f, 0.63f, 0.6f};
  static const float pewter[] = {0.11f, 0.06f, 0.11f, 0.43f, 0.47f, 0.54f, 0.33f, 0.33f, 0.52f, 0.08f};
  static const float gold[] = {0.25f, 0.2f, 0.07f, 0.75f, 0.61f, 0.23f, 0.63f, 0.56f, 0.37f, 0.4f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -9.0f);
  glFrontFace(GL_CW);
  glPushMatrix(); glTranslatef(-2.2f, 1.0f, 0.0f); glRotatef(20.0f, 1.0f, 0.0f, 0.0f); material(brass); glutSolidTeapot(1.0); glPopMatrix();
  glPushMatrix(); glTranslatef(1.2f, 1.1f, 0.0f); glRotatef(-30.0f, 0.0f, 1.0f, 0.0f); material(jade); glutSolidTeapot(0.7); glPopMatrix();
  glPushMatrix(); glTranslatef(-2.0f, -1.4f, 0.0f); glRotatef(30.0f, 1.0f, 0.0f, 0.0f); material(ruby); glutSolidTeacup(1.6); glPopMatrix();
  glPushMatrix(); glTranslatef(0.4f, -1.2f, 0.0f); glRotatef(60.0f, 0.0f, 0.0f, 1.0f); material(pewter); glutSolidTeaspoon(1.8); glPopMatrix();
  glPushMatrix(); glTranslatef(2.6f, -1.2f, 0.0f); glRotatef(40.0f, 1.0f, 1.0f, 0.0f); material(gold); glutWireTeapot(0.8); glPopMatrix();
  glFrontFace(GL_CCW);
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
  static const GLfloat p0[] = {2.0f, 3.0f, 4.0f, 0.0f}, p1[] = {-4.0f, -1.0f, 2.0f, 1.0f};
  static const GLfloat blue[] = {0.2f, 0.25f, 0.5f, 1.0f}, ambient[] = {0.25f, 0.25f, 0.25f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("teaset");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, p0);
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glClearColor(0.9f, 0.9f, 0.85f, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

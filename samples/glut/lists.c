/* Display lists as older programs built scenes from them: a list per part, lists that call
 * lists (two levels deep), a list compiled and run at once (GL_COMPILE_AND_EXECUTE), lists
 * holding matrices, materials and a light, called through glCallLists with GL_UNSIGNED_BYTE,
 * GL_SHORT and GL_2_BYTES names under glListBase, and a list deleted and built again. An
 * ordinary GLUT program. */
#include <GL/glut.h>

static GLuint base;

static void square(void) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(-0.4f, -0.4f, 0.0f); glVertex3f(0.4f, -0.4f, 0.0f); glVertex3f(0.4f, 0.4f, 0.0f); glVertex3f(-0.4f, 0.4f, 0.0f);
  glEnd();
}

static void build(void) {
  static const GLfloat red[] = {0.9f, 0.2f, 0.2f, 1.0f}, green[] = {0.2f, 0.8f, 0.3f, 1.0f}, blue[] = {0.3f, 0.4f, 1.0f, 1.0f};
  static const GLfloat warm[] = {1.0f, 0.8f, 0.6f, 1.0f};
  base = glGenLists(8);
  glNewList(base + 0, GL_COMPILE); square(); glEndList();
  glNewList(base + 1, GL_COMPILE); glMaterialfv(GL_FRONT, GL_DIFFUSE, red); glCallList(base + 0); glEndList();
  glNewList(base + 2, GL_COMPILE); glMaterialfv(GL_FRONT, GL_DIFFUSE, green); glutSolidSphere(0.4, 12, 8); glEndList();
  glNewList(base + 3, GL_COMPILE); /* a row: a list of lists, each moved along */
  glPushMatrix(); glCallList(base + 1); glTranslatef(1.0f, 0.0f, 0.0f); glCallList(base + 2);
  glTranslatef(1.0f, 0.0f, 0.0f); glRotatef(30.0f, 0.0f, 0.0f, 1.0f); glCallList(base + 1); glPopMatrix();
  glEndList();
  glNewList(base + 4, GL_COMPILE); glLightfv(GL_LIGHT1, GL_DIFFUSE, warm); glEnable(GL_LIGHT1); glEndList();
  glNewList(base + 5, GL_COMPILE); glMaterialfv(GL_FRONT, GL_DIFFUSE, blue); glutSolidTorus(0.12, 0.3, 8, 16); glEndList();
}

static void display(void) {
  static const GLubyte bytes[] = {3};
  static const GLshort shorts[] = {5, 2};
  static const GLubyte two_bytes[] = {0, 1, 0, 5};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(-1.0f, 0.0f, -6.0f);
  glListBase(base);
  glPushMatrix(); glTranslatef(-0.5f, 1.2f, 0.0f); glCallLists(1, GL_UNSIGNED_BYTE, bytes); glPopMatrix();
  glCallList(base + 4); /* the light, from a list */
  glPushMatrix(); glTranslatef(-0.5f, 0.0f, 0.0f); glCallLists(2, GL_SHORT, shorts); glPopMatrix();
  glPushMatrix(); glTranslatef(1.5f, 0.0f, 0.0f); glCallLists(2, GL_2_BYTES, two_bytes); glPopMatrix();
  glDeleteLists(base + 2, 1); /* built again, as another sphere */
  glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
  glPushMatrix(); glTranslatef(0.5f, -1.3f, 0.0f); glutSolidSphere(0.5, 16, 12); glPopMatrix();
  glEndList();
  glDisable(GL_LIGHT1);
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 2.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  static const GLfloat p0[] = {1.0f, 2.0f, 3.0f, 0.0f}, p1[] = {-2.0f, -1.0f, 1.0f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("lists");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, p0);
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  build();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

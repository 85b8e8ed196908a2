/* Colour material in the call orderings that old programs used, one strip each: glColor once
 * tracking is on, glColor per vertex while tracking, glMaterial on a tracked parameter (ignored
 * while tracking), tracking turned off (the last colour stays in the material), and a display
 * list of colours and materials called under two current colours. (glColor before tracking is
 * enabled is where Mesa departs from GL 2.1: docs/MESA_DIFFERENCES.md.) An ordinary GLUT
 * program. */
#include <GL/glut.h>

static GLuint strip_list;

static void strip(float y) {
  int i;
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 8; ++i) {
    const float x = -3.6f + 0.9f * (float)i;
    glNormal3f(0.1f * (float)(i - 4), 0.2f, 1.0f);
    glVertex3f(x, y - 0.35f, 0.0f);
    glVertex3f(x, y + 0.35f, 0.0f);
  }
  glEnd();
}

static void display(void) {
  static const GLfloat blue[] = {0.1f, 0.2f, 0.9f, 1.0f}, grey[] = {0.5f, 0.5f, 0.5f, 1.0f};
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey);

  glColorMaterial(GL_FRONT, GL_DIFFUSE); /* tracking, then a colour */
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.9f, 0.3f, 0.1f);
  strip(2.4f);

  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE); /* per vertex while tracking */
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 8; ++i) {
    const float x = -3.6f + 0.9f * (float)i;
    glColor3f(0.1f * (float)i, 1.0f - 0.1f * (float)i, 0.5f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(x, 1.1f, 0.0f);
    glVertex3f(x, 1.8f, 0.0f);
  }
  glEnd();

  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue); /* tracked: ignored */
  glColor3f(0.2f, 0.8f, 0.3f);
  strip(0.3f);

  glDisable(GL_COLOR_MATERIAL); /* the green stays in the material */
  glColor3f(1.0f, 0.0f, 1.0f);
  strip(-0.6f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue); /* now it takes effect */
  strip(-1.5f);

  glEnable(GL_COLOR_MATERIAL); /* the list's colours, under two current colours */
  glColor3f(1.0f, 1.0f, 0.0f);
  glPushMatrix();
  glTranslatef(0.0f, -2.4f, 0.0f);
  glScalef(0.5f, 1.0f, 1.0f);
  glTranslatef(-3.6f, 0.0f, 0.0f);
  glCallList(strip_list);
  glColor3f(0.0f, 1.0f, 1.0f);
  glTranslatef(7.2f, 0.0f, 0.0f);
  glCallList(strip_list);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-4.0, 4.0, -3.0, 3.0, -5.0, 5.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f}, specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("colormat");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  strip_list = glGenLists(1);
  glNewList(strip_list, GL_COMPILE);
  glBegin(GL_QUAD_STRIP); /* the current colour at the call, then colours of its own */
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(0.0f, -0.35f, 0.0f);
  glVertex3f(0.0f, 0.35f, 0.0f);
  glColor3f(0.8f, 0.2f, 0.2f);
  glVertex3f(3.6f, -0.35f, 0.0f);
  glVertex3f(3.6f, 0.35f, 0.0f);
  glEnd();
  glEndList();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

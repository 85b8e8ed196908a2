/* glMaterial between glBegin and glEnd, as GL allows: a strip whose diffuse colour changes at
 * every vertex pair, a fan whose shininess and emission change per vertex, and a quad strip of
 * per-vertex specular colours, under a local light. An ordinary GLUT program. */
#include <GL/glut.h>

static void display(void) {
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i <= 10; ++i) {
    const GLfloat diffuse[] = {(float)i / 10.0f, 0.3f, 1.0f - (float)i / 10.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glNormal3f(-0.3f + 0.06f * (float)i, 0.0f, 1.0f);
    glVertex3f(-2.5f + 0.5f * (float)i, 0.4f, 0.0f);
    glVertex3f(-2.5f + 0.5f * (float)i, 1.6f, 0.0f);
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(-1.2f, -1.0f, 0.0f);
  for (i = 0; i <= 8; ++i) {
    const GLfloat emission[] = {0.05f * (float)i, 0.0f, 0.0f, 1.0f};
    glMaterialf(GL_FRONT, GL_SHININESS, 4.0f + 12.0f * (float)i);
    glMaterialfv(GL_FRONT, GL_EMISSION, emission);
    glNormal3f(0.1f * (float)(i - 4), 0.1f, 1.0f);
    glVertex3f(-1.2f + 1.0f * (float)(i % 3 - 1) * 0.0f + 0.9f * (float)(i - 4) / 4.0f, -1.0f + 0.9f * (float)(8 - (i - 4) * (i - 4)) / 8.0f - 0.2f, 0.0f);
  }
  glEnd();
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 6; ++i) {
    const GLfloat specular[] = {1.0f - (float)i / 6.0f, (float)i / 6.0f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glNormal3f(0.0f, -0.2f + 0.07f * (float)i, 1.0f);
    glVertex3f(0.4f + 0.35f * (float)i, -1.8f, 0.0f);
    glVertex3f(0.4f + 0.35f * (float)i, -0.2f, 0.0f);
  }
  glEnd();
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {1.0f, 1.0f, 2.0f, 1.0f}, white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("begin_material");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

/* GL_FLAT on every primitive type, each vertex with its own colour (colour material) and
 * normal, so that the provoking vertex GL 2.1 names (table 2.12) is what shows: triangles,
 * strips, fans, quads, quad strips and a polygon, under a local light with local viewer. An
 * ordinary GLUT program. */
#include <GL/glut.h>

static void vertex(int k, float x, float y) {
  glColor3f((float)(k % 3 == 0), (float)(k % 3 == 1), (float)(k % 3 == 2) * 0.8f + 0.2f * (float)(k % 2));
  glNormal3f(0.15f * (float)(k % 4) - 0.2f, 0.1f * (float)(k % 3) - 0.1f, 1.0f);
  glVertex3f(x, y, 0.0f);
}

static void display(void) {
  int k = 0, i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glBegin(GL_TRIANGLES);
  vertex(k++, -2.8f, 0.2f); vertex(k++, -1.6f, 0.2f); vertex(k++, -2.2f, 1.6f);
  vertex(k++, -1.4f, 0.2f); vertex(k++, -0.4f, 0.4f); vertex(k++, -1.0f, 1.6f);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i < 6; ++i) vertex(k++, -0.2f + 0.45f * (float)(i / 2), i % 2 ? 1.6f : 0.2f);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  vertex(k++, 2.1f, 0.9f);
  for (i = 0; i < 5; ++i) vertex(k++, 2.1f + 0.7f * (float)(i == 0 || i == 4 ? 1 : i == 2 ? -1 : 0), 0.9f + 0.7f * (float)(i == 1 ? 1 : i == 3 ? -1 : 0));
  glEnd();
  glBegin(GL_QUADS);
  vertex(k++, -2.8f, -1.6f); vertex(k++, -1.8f, -1.6f); vertex(k++, -1.8f, -0.4f); vertex(k++, -2.8f, -0.4f);
  glEnd();
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i < 8; ++i) vertex(k++, -1.5f + 0.5f * (float)(i / 2), i % 2 ? -0.4f : -1.6f);
  glEnd();
  glBegin(GL_POLYGON);
  vertex(k++, 1.2f, -1.6f); vertex(k++, 2.4f, -1.5f); vertex(k++, 2.7f, -0.8f); vertex(k++, 2.0f, -0.3f); vertex(k++, 1.2f, -0.6f);
  glEnd();
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-3.0, 3.0, -2.25, 2.25, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {0.5f, 1.0f, 3.0f, 1.0f}, white[] = {0.7f, 0.7f, 0.7f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("flat");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_FLAT);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

/* Twelve spheres in three rows, each drawn with its own material between glPushAttrib and
 * glPopAttrib, under a positional, attenuated light and a dim directional one; the view is set
 * with gluPerspective and gluLookAt. An ordinary GLUT program, as classic material demos were
 * written: its own sphere of quad strips, no GLU quadrics. */
#include <math.h>

#include <GL/glut.h>
#include <GL/glu.h>

static void sphere(float radius, int slices, int stacks) {
  const float pi = 3.14159265f;
  int i, j;
  for (i = 0; i < stacks; ++i) {
    const float a0 = pi * ((float)i / stacks - 0.5f), a1 = pi * ((float)(i + 1) / stacks - 0.5f);
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= slices; ++j) {
      const float b = 2.0f * pi * (float)j / slices;
      glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
      glVertex3f(radius * cosf(a1) * cosf(b), radius * sinf(a1), radius * cosf(a1) * sinf(b));
      glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
      glVertex3f(radius * cosf(a0) * cosf(b), radius * sinf(a0), radius * cosf(a0) * sinf(b));
    }
    glEnd();
  }
}

static void display(void) {
  /* ambient, diffuse, specular, shininess: metals, plastics and rubbers */
  static const GLfloat materials[12][10] = {
      {0.25f, 0.20f, 0.07f, 0.75f, 0.61f, 0.23f, 0.63f, 0.56f, 0.37f, 51.2f},
      {0.19f, 0.19f, 0.19f, 0.51f, 0.51f, 0.51f, 0.51f, 0.51f, 0.51f, 51.2f},
      {0.19f, 0.07f, 0.02f, 0.70f, 0.27f, 0.08f, 0.26f, 0.14f, 0.09f, 12.8f},
      {0.21f, 0.13f, 0.05f, 0.71f, 0.43f, 0.18f, 0.39f, 0.27f, 0.17f, 25.6f},
      {0.00f, 0.00f, 0.00f, 0.55f, 0.55f, 0.55f, 0.70f, 0.70f, 0.70f, 32.0f},
      {0.00f, 0.10f, 0.06f, 0.00f, 0.51f, 0.51f, 0.50f, 0.50f, 0.50f, 32.0f},
      {0.00f, 0.00f, 0.00f, 0.10f, 0.35f, 0.10f, 0.45f, 0.55f, 0.45f, 32.0f},
      {0.00f, 0.00f, 0.00f, 0.50f, 0.00f, 0.00f, 0.70f, 0.60f, 0.60f, 32.0f},
      {0.02f, 0.02f, 0.02f, 0.01f, 0.01f, 0.01f, 0.40f, 0.40f, 0.40f, 10.0f},
      {0.00f, 0.05f, 0.05f, 0.40f, 0.50f, 0.50f, 0.04f, 0.70f, 0.70f, 10.0f},
      {0.05f, 0.00f, 0.00f, 0.50f, 0.40f, 0.40f, 0.70f, 0.04f, 0.04f, 10.0f},
      {0.05f, 0.05f, 0.00f, 0.50f, 0.50f, 0.40f, 0.70f, 0.70f, 0.04f, 10.0f}};
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (i = 0; i < 12; ++i) {
    const GLfloat* m = materials[i];
    const GLfloat ambient[4] = {m[0], m[1], m[2], 1.0f}, diffuse[4] = {m[3], m[4], m[5], 1.0f};
    const GLfloat specular[4] = {m[6], m[7], m[8], 1.0f};
    glPushAttrib(GL_LIGHTING_BIT);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, m[9]);
    glPushMatrix();
    glTranslatef(-3.3f + 2.2f * (float)(i % 4), 2.2f - 2.2f * (float)(i / 4), 0.0f);
    sphere(0.9f, 24, 12);
    glPopMatrix();
    glPopAttrib();
  }
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  static const GLfloat lamp[] = {2.0f, 3.0f, 6.0f, 1.0f}, fill[] = {-1.0f, -0.5f, 1.0f, 0.0f};
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f}, dim[] = {0.3f, 0.3f, 0.35f, 1.0f};
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (GLdouble)width / (GLdouble)height, 1.0, 40.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, 12.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  /* Both lights are placed under the view, so they stay put as the spheres do. */
  glLightfv(GL_LIGHT0, GL_POSITION, lamp);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
  glLightfv(GL_LIGHT1, GL_POSITION, fill);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, dim);
}

int main(int argc, char** argv) {
  static const GLfloat ambient[] = {0.3f, 0.3f, 0.3f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("materials");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_DEPTH_TEST);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glClearColor(0.9f, 0.9f, 0.85f, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

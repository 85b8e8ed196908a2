/* Bezier surfaces as the classic evaluator demos drew them: a bicubic patch through
 * glMap2f(GL_MAP2_VERTEX_3) lit by GL_AUTO_NORMAL's analytic normals and drawn by glMapGrid2f
 * and glEvalMesh2, the same patch as a wire mesh (GL_LINE) beside it, and a rational patch
 * (GL_MAP2_VERTEX_4) evaluated point by point with glEvalCoord2f inside glBegin. An ordinary
 * GLUT program. */
#include <GL/glut.h>

static const GLfloat patch[4][4][3] = {
    {{-1.5f, -1.5f, 2.0f}, {-0.5f, -1.5f, 1.0f}, {0.5f, -1.5f, -1.0f}, {1.5f, -1.5f, 1.5f}},
    {{-1.5f, -0.5f, 1.0f}, {-0.5f, -0.5f, 3.0f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -1.0f}},
    {{-1.5f, 0.5f, 2.5f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 1.5f}, {1.5f, 0.5f, 2.0f}},
    {{-1.5f, 1.5f, -2.0f}, {-0.5f, 1.5f, -2.0f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, -1.0f}}};

static const GLfloat dome[3][3][4] = {
    {{-1.0f, -1.0f, 0.0f, 1.0f}, {0.0f, -1.4f, 0.7f, 1.4f}, {1.0f, -1.0f, 0.0f, 1.0f}},
    {{-1.4f, 0.0f, 0.7f, 1.4f}, {0.0f, 0.0f, 2.0f, 2.0f}, {1.4f, 0.0f, 0.7f, 1.4f}},
    {{-1.0f, 1.0f, 0.0f, 1.0f}, {0.0f, 1.4f, 0.7f, 1.4f}, {1.0f, 1.0f, 0.0f, 1.0f}}};

static void material(float r, float g, float b) {
  const GLfloat diffuse[] = {r, g, b, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
}

static void display(void) {
  int i, j;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -12.0f);

  glPushMatrix(); /* the lit patch */
  glTranslatef(-2.6f, 0.8f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &patch[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glMapGrid2f(16, 0.0f, 1.0f, 16, 0.0f, 1.0f);
  material(0.9f, 0.5f, 0.2f);
  glEvalMesh2(GL_FILL, 0, 16, 0, 16);
  glPopMatrix();

  glPushMatrix(); /* the same patch as a wire mesh */
  glTranslatef(2.6f, 0.8f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
  glMapGrid2f(8, 0.0f, 1.0f, 8, 0.0f, 1.0f);
  material(0.3f, 0.9f, 0.5f);
  glEvalMesh2(GL_LINE, 0, 8, 0, 8);
  glDisable(GL_MAP2_VERTEX_3);
  glPopMatrix();

  glPushMatrix(); /* a rational dome, evaluated vertex by vertex */
  glTranslatef(0.0f, -2.2f, 0.0f);
  glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
  glMap2f(GL_MAP2_VERTEX_4, 0.0f, 1.0f, 4, 3, 0.0f, 1.0f, 12, 3, &dome[0][0][0]);
  glEnable(GL_MAP2_VERTEX_4);
  material(0.4f, 0.5f, 1.0f);
  for (j = 0; j < 10; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 10; ++i) {
      glEvalCoord2f((GLfloat)i / 10.0f, (GLfloat)j / 10.0f);
      glEvalCoord2f((GLfloat)i / 10.0f, (GLfloat)(j + 1) / 10.0f);
    }
    glEnd();
  }
  glDisable(GL_MAP2_VERTEX_4);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 3.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {0.0f, 2.0f, 4.0f, 0.0f}, specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("evaluators");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
  glClearColor(0.12f, 0.1f, 0.1f, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

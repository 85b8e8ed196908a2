/* The drawing state around lighting: two views side by side, each with its own viewport set in
 * the reshape callback; back faces culled on a closed shape, a sphere drawn as lines in front
 * and filled behind (glPolygonMode per face), a decal on a floor drawn with glPolygonOffset and
 * GL_LEQUAL, a quad
 * drawn without depth writes (glDepthMask) so that what follows shows through where it is
 * behind, a scissor box, large points and a clear colour. An ordinary GLUT program. */
#include <GL/glut.h>

static int window_width = 320, window_height = 240;

static void material(float r, float g, float b) {
  const GLfloat diffuse[] = {r, g, b, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
}

static void floor_and_decal(void) {
  glNormal3f(0.0f, 1.0f, 0.0f);
  material(0.6f, 0.6f, 0.6f);
  glBegin(GL_QUADS);
  glVertex3f(-3.0f, -1.0f, 3.0f); glVertex3f(3.0f, -1.0f, 3.0f); glVertex3f(3.0f, -1.0f, -3.0f); glVertex3f(-3.0f, -1.0f, -3.0f);
  glEnd();
  glDepthFunc(GL_LEQUAL); /* the decal lies on the floor, pulled forward by a polygon offset */
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -2.0f);
  material(0.9f, 0.2f, 0.2f);
  glBegin(GL_TRIANGLES);
  glVertex3f(-1.0f, -1.0f, 1.5f); glVertex3f(1.0f, -1.0f, 1.5f); glVertex3f(0.0f, -1.0f, -0.5f);
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthFunc(GL_LESS);
}

static void view(int left) {
  glViewport(left ? 0 : window_width / 2, 0, window_width / 2, window_height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.9, 0.9, 2.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -8.0f);
  glRotatef(left ? 20.0f : 35.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(left ? -30.0f : 40.0f, 0.0f, 1.0f, 0.0f);
  floor_and_decal();

  glEnable(GL_CULL_FACE); /* a closed cube: its back faces need not be drawn */
  material(0.3f, 0.5f, 0.9f);
  glPushMatrix();
  glTranslatef(-1.2f, 0.0f, 0.0f);
  glutSolidCube(1.2);
  glPopMatrix();
  glDisable(GL_CULL_FACE);

  glPolygonMode(GL_FRONT, GL_LINE); /* the sphere's front as lines, its inside filled */
  glPolygonMode(GL_BACK, GL_FILL);
  material(0.9f, 0.8f, 0.3f);
  glPushMatrix();
  glTranslatef(1.2f, 0.2f, 0.0f);
  glutSolidSphere(0.9, 12, 8);
  glPopMatrix();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  glDepthMask(GL_FALSE); /* a pane that keeps no depth: the torus behind it still draws */
  material(0.4f, 0.9f, 0.5f);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);
  glVertex3f(-0.8f, 0.0f, 1.5f); glVertex3f(0.8f, 0.0f, 1.5f); glVertex3f(0.8f, 1.6f, 1.5f); glVertex3f(-0.8f, 1.6f, 1.5f);
  glEnd();
  glDepthMask(GL_TRUE);
  material(0.8f, 0.4f, 0.8f);
  glPushMatrix();
  glTranslatef(0.0f, 0.8f, 0.5f);
  glutSolidTorus(0.2, 0.6, 8, 16);
  glPopMatrix();

  glPointSize(4.0f);
  material(1.0f, 1.0f, 1.0f);
  glBegin(GL_POINTS);
  glVertex3f(-2.5f, 1.5f, 0.0f); glVertex3f(2.5f, 1.5f, 0.0f); glVertex3f(0.0f, 2.2f, 0.0f);
  glEnd();
  glPointSize(1.0f);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  view(1);
  glEnable(GL_SCISSOR_TEST); /* the right view is cut to a box */
  glScissor(window_width / 2 + 10, 20, window_width / 2 - 30, window_height - 60);
  view(0);
  glDisable(GL_SCISSOR_TEST);
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  window_width = width;
  window_height = height;
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {2.0f, 5.0f, 4.0f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("raster");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glClearColor(0.15f, 0.2f, 0.3f, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

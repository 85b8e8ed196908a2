/* GLU's quadrics in every normal mode and orientation: a row of spheres, cylinders, cones, disks
 * and partial disks drawn smooth, flat and inside out, and lines and points at the back, each in
 * its own material under two lights. An ordinary GLUT program. */
#include <GL/glut.h>
#include <GL/glu.h>

static GLUquadric* quadric;

static void material(float r, float g, float b) {
  const GLfloat diffuse[] = {r, g, b, 1.0f}, specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
}

static void at(float x, float y, void (*draw)(void)) {
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  draw();
  glPopMatrix();
}

static void sphere(void) { gluSphere(quadric, 0.7, 14, 9); }
static void cylinder(void) { gluCylinder(quadric, 0.6, 0.3, 1.2, 12, 3); }
static void cone(void) { gluCylinder(quadric, 0.7, 0.0, 1.2, 10, 2); }
static void disk(void) { gluDisk(quadric, 0.25, 0.7, 12, 3); }
static void partial(void) { gluPartialDisk(quadric, 0.0, 0.7, 10, 2, 30.0, 250.0); }

static void row(float y) {
  at(-3.2f, y, sphere);
  at(-1.6f, y, cylinder);
  at(0.0f, y, cone);
  at(1.6f, y, disk);
  at(3.2f, y, partial);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -10.0f);
  gluQuadricOrientation(quadric, GLU_OUTSIDE);
  gluQuadricDrawStyle(quadric, GLU_FILL);
  gluQuadricNormals(quadric, GLU_SMOOTH);
  material(0.8f, 0.3f, 0.2f);
  row(2.0f);
  gluQuadricNormals(quadric, GLU_FLAT);
  material(0.2f, 0.7f, 0.3f);
  row(0.3f);
  gluQuadricNormals(quadric, GLU_SMOOTH);
  gluQuadricOrientation(quadric, GLU_INSIDE);
  material(0.3f, 0.4f, 0.9f);
  row(-1.4f);
  gluQuadricOrientation(quadric, GLU_OUTSIDE);
  gluQuadricDrawStyle(quadric, GLU_LINE);
  material(0.9f, 0.9f, 0.4f);
  at(-2.4f, -2.9f, sphere);
  at(-0.8f, -2.9f, cylinder);
  gluQuadricDrawStyle(quadric, GLU_SILHOUETTE);
  at(0.8f, -2.9f, disk);
  gluQuadricDrawStyle(quadric, GLU_POINT);
  at(2.4f, -2.9f, sphere);
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)width / height, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  static const GLfloat p0[] = {-3.0f, 4.0f, 5.0f, 0.0f}, p1[] = {4.0f, -1.0f, 3.0f, 1.0f};
  static const GLfloat c1[] = {0.5f, 0.5f, 0.7f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("quadrics");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, p0);
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, c1);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  quadric = gluNewQuadric();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

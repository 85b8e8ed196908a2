/* The light model's options and the normal's: a local viewer with separate specular colour,
 * an attenuated spotlight with a fractional exponent, GL_RESCALE_NORMAL on uniformly scaled
 * spheres and GL_NORMALIZE on a squashed one, and global ambient light. An ordinary GLUT
 * program. */
#include <GL/glut.h>

static void sphere(float x, float y, float scale_x, float scale_y, float scale_z, float r, float g, float b) {
  const GLfloat diffuse[] = {r, g, b, 1.0f};
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glScalef(scale_x, scale_y, scale_z);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glutSolidSphere(1.0, 24, 16);
  glPopMatrix();
}

static void display(void) {
  static const GLfloat spot_position[] = {0.0f, 3.0f, 2.0f, 1.0f}, spot_direction[] = {0.0f, -1.0f, -0.6f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -7.0f);
  glLightfv(GL_LIGHT1, GL_POSITION, spot_position);
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot_direction);
  glEnable(GL_RESCALE_NORMAL);
  sphere(-2.0f, 0.8f, 0.5f, 0.5f, 0.5f, 0.9f, 0.4f, 0.3f);
  sphere(0.0f, 0.8f, 0.7f, 0.7f, 0.7f, 0.3f, 0.8f, 0.4f);
  sphere(2.0f, 0.8f, 0.4f, 0.4f, 0.4f, 0.4f, 0.5f, 0.9f);
  glDisable(GL_RESCALE_NORMAL);
  glEnable(GL_NORMALIZE);
  sphere(-1.0f, -1.2f, 0.9f, 0.45f, 0.6f, 0.9f, 0.8f, 0.3f);
  sphere(1.2f, -1.2f, 0.5f, 0.8f, 0.5f, 0.8f, 0.3f, 0.8f);
  glDisable(GL_NORMALIZE);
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
  static const GLfloat p0[] = {-3.0f, 2.0f, 4.0f, 1.0f}, specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat spot_color[] = {0.9f, 0.9f, 0.6f, 1.0f}, ambient[] = {0.15f, 0.1f, 0.2f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("local_viewer");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, p0);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.01f);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, spot_color);
  glLightfv(GL_LIGHT1, GL_SPECULAR, spot_color);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40.0f);
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 7.5f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.15f);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

/* A positional light carried by the modelview: glLightfv(GL_POSITION) is called under a
 * rotation, so the light circles the scene while the camera stays; a small emissive sphere
 * marks where it is. */
#include "sample.h"

const char* sample_name = "moving_light";

void sample_display(void) {
  static const GLfloat light_position[] = {0.0f, 0.0f, 2.2f, 1.0f};
  static const GLfloat warm[] = {1.0f, 0.9f, 0.7f, 1.0f};
  static const GLfloat blue[] = {0.3f, 0.4f, 0.9f, 1.0f};
  static const GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);

  glPushMatrix();
  glRotatef(60.0f, 0.0f, 1.0f, 0.0f);
  glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
  glLightfv(GL_LIGHT0, GL_SPECULAR, warm);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.1f);
  glTranslatef(0.0f, 0.0f, 2.2f);
  glMaterialfv(GL_FRONT, GL_EMISSION, warm);
  sample_sphere(0.08, 12, 6);
  glMaterialfv(GL_FRONT, GL_EMISSION, none);
  glPopMatrix();

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
  glMaterialfv(GL_FRONT, GL_SPECULAR, warm);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  sample_sphere(1.0, 40, 20);
}

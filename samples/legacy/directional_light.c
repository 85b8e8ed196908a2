/* One white directional light on a grey sphere with a specular highlight: the first lighting
 * program of every GL course. */
#include "sample.h"

const char* sample_name = "directional_light";

void sample_display(void) {
  static const GLfloat light_position[] = {1.0f, 1.0f, 1.0f, 0.0f};
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat grey[] = {0.6f, 0.6f, 0.7f, 1.0f};

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);

  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
  sample_sphere(1.2, 48, 24);
}

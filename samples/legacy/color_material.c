/* Colour material: glColor drives the ambient and diffuse reflectance of a ring of spheres, so
 * that one material serves every colour; the specular stays the material's own. */
#include <math.h>

#include "sample.h"

const char* sample_name = "color_material";

void sample_display(void) {
  static const GLfloat light_position[] = {-1.0f, 2.0f, 3.0f, 0.0f};
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  int i;

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.8, 0.8, 2.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -8.0f);

  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 64.0f);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);

  for (i = 0; i < 8; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / 8.0;
    glColor3f((float)(0.5 + 0.5 * cos(a)), (float)(0.5 + 0.5 * cos(a + 2.094)), (float)(0.5 + 0.5 * cos(a + 4.189)));
    glPushMatrix();
    glTranslated(2.2 * cos(a), 2.2 * sin(a), 0.0);
    sample_sphere(0.7, 24, 12);
    glPopMatrix();
  }
}

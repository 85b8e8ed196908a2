/* Two-sided lighting with separate specular: an open cylinder whose inside shows the back
 * material, lit by a local viewer, with the highlight added after the diffuse colour
 * (GL_SEPARATE_SPECULAR_COLOR). */
#include <math.h>

#include "sample.h"

const char* sample_name = "two_sided";

void sample_display(void) {
  static const GLfloat light_position[] = {2.0f, -4.0f, 2.0f, 1.0f};
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat outside[] = {0.8f, 0.5f, 0.1f, 1.0f};
  static const GLfloat inside[] = {0.1f, 0.5f, 0.8f, 1.0f};
  const double pi = 3.14159265358979323846;
  int i;

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);

  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, outside);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, inside);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);

  /* Outward normals, wound counter-clockwise seen from outside; seen from inside, the faces
   * are back faces and lit with the back material and -n. */
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 48; ++i) {
    const double a = 2.0 * pi * i / 48.0;
    glNormal3d(cos(a), sin(a), 0.0);
    glVertex3d(1.1 * cos(a), 1.1 * sin(a), 1.0);
    glVertex3d(1.1 * cos(a), 1.1 * sin(a), -1.0);
  }
  glEnd();
}

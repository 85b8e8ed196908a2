/* Three coloured spotlights with distance attenuation on a finely divided floor: the cones,
 * their soft edges (spot exponent) and their fall-off with distance. */
#include "sample.h"

const char* sample_name = "spotlights";

static void spot(GLenum light, const GLfloat* position, const GLfloat* color) {
  static const GLfloat down[] = {0.0f, -1.0f, 0.0f};
  glLightfv(light, GL_POSITION, position);
  glLightfv(light, GL_SPOT_DIRECTION, down);
  glLightfv(light, GL_DIFFUSE, color);
  glLightfv(light, GL_SPECULAR, color);
  glLightf(light, GL_SPOT_CUTOFF, 30.0f);
  glLightf(light, GL_SPOT_EXPONENT, 4.0f);
  glLightf(light, GL_LINEAR_ATTENUATION, 0.2f);
  glEnable(light);
}

void sample_display(void) {
  static const GLfloat p0[] = {-1.5f, 3.0f, 0.0f, 1.0f}, c0[] = {1.0f, 0.3f, 0.3f, 1.0f};
  static const GLfloat p1[] = {1.5f, 3.0f, 0.0f, 1.0f}, c1[] = {0.3f, 1.0f, 0.3f, 1.0f};
  static const GLfloat p2[] = {0.0f, 3.0f, -2.0f, 1.0f}, c2[] = {0.3f, 0.3f, 1.0f, 1.0f};
  static const GLfloat floor_color[] = {0.8f, 0.8f, 0.8f, 1.0f};
  static const GLfloat dark[] = {0.05f, 0.05f, 0.05f, 1.0f};
  int i, j;

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -1.0f, -6.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);

  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dark);
  glEnable(GL_LIGHTING);
  spot(GL_LIGHT0, p0, c0);
  spot(GL_LIGHT1, p1, c1);
  spot(GL_LIGHT2, p2, c2);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_color);

  glNormal3f(0.0f, 1.0f, 0.0f);
  for (i = 0; i < 40; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= 40; ++j) {
      glVertex3f(-4.0f + 0.2f * (float)j, 0.0f, -4.0f + 0.2f * (float)(i + 1));
      glVertex3f(-4.0f + 0.2f * (float)j, 0.0f, -4.0f + 0.2f * (float)i);
    }
    glEnd();
  }
}

/* The 24 classic materials (emerald ... yellow rubber) on a 6 x 4 grid of spheres, under one
 * directional light: the values are those of SGI's teapots demo (Mark J. Kilgard, 1994), whose
 * shininess is given as a fraction of 128. */
#include "sample.h"

const char* sample_name = "materials";

struct material {
  const char* name;
  GLfloat ambient[4], diffuse[4], specular[4];
  GLfloat shininess; /* times 128 */
};

static const struct material materials[24] = {
    {"emerald", {0.0215f, 0.1745f, 0.0215f, 1.0f}, {0.07568f, 0.61424f, 0.07568f, 1.0f}, {0.633f, 0.727811f, 0.633f, 1.0f}, 0.6f},
    {"jade", {0.135f, 0.2225f, 0.1575f, 1.0f}, {0.54f, 0.89f, 0.63f, 1.0f}, {0.316228f, 0.316228f, 0.316228f, 1.0f}, 0.1f},
    {"obsidian", {0.05375f, 0.05f, 0.06625f, 1.0f}, {0.18275f, 0.17f, 0.22525f, 1.0f}, {0.332741f, 0.328634f, 0.346435f, 1.0f}, 0.3f},
    {"pearl", {0.25f, 0.20725f, 0.20725f, 1.0f}, {1.0f, 0.829f, 0.829f, 1.0f}, {0.296648f, 0.296648f, 0.296648f, 1.0f}, 0.088f},
    {"ruby", {0.1745f, 0.01175f, 0.01175f, 1.0f}, {0.61424f, 0.04136f, 0.04136f, 1.0f}, {0.727811f, 0.626959f, 0.626959f, 1.0f}, 0.6f},
    {"turquoise", {0.1f, 0.18725f, 0.1745f, 1.0f}, {0.396f, 0.74151f, 0.69102f, 1.0f}, {0.297254f, 0.30829f, 0.306678f, 1.0f}, 0.1f},
    {"brass", {0.329412f, 0.223529f, 0.027451f, 1.0f}, {0.780392f, 0.568627f, 0.113725f, 1.0f}, {0.992157f, 0.941176f, 0.807843f, 1.0f}, 0.21794872f},
    {"bronze", {0.2125f, 0.1275f, 0.054f, 1.0f}, {0.714f, 0.4284f, 0.18144f, 1.0f}, {0.393548f, 0.271906f, 0.166721f, 1.0f}, 0.2f},
    {"chrome", {0.25f, 0.25f, 0.25f, 1.0f}, {0.4f, 0.4f, 0.4f, 1.0f}, {0.774597f, 0.774597f, 0.774597f, 1.0f}, 0.6f},
    {"copper", {0.19125f, 0.0735f, 0.0225f, 1.0f}, {0.7038f, 0.27048f, 0.0828f, 1.0f}, {0.256777f, 0.137622f, 0.086014f, 1.0f}, 0.1f},
    {"gold", {0.24725f, 0.1995f, 0.0745f, 1.0f}, {0.75164f, 0.60648f, 0.22648f, 1.0f}, {0.628281f, 0.555802f, 0.366065f, 1.0f}, 0.4f},
    {"silver", {0.19225f, 0.19225f, 0.19225f, 1.0f}, {0.50754f, 0.50754f, 0.50754f, 1.0f}, {0.508273f, 0.508273f, 0.508273f, 1.0f}, 0.4f},
    {"black plastic", {0.0f, 0.0f, 0.0f, 1.0f}, {0.01f, 0.01f, 0.01f, 1.0f}, {0.50f, 0.50f, 0.50f, 1.0f}, 0.25f},
    {"cyan plastic", {0.0f, 0.1f, 0.06f, 1.0f}, {0.0f, 0.50980392f, 0.50980392f, 1.0f}, {0.50196078f, 0.50196078f, 0.50196078f, 1.0f}, 0.25f},
    {"green plastic", {0.0f, 0.0f, 0.0f, 1.0f}, {0.1f, 0.35f, 0.1f, 1.0f}, {0.45f, 0.55f, 0.45f, 1.0f}, 0.25f},
    {"red plastic", {0.0f, 0.0f, 0.0f, 1.0f}, {0.5f, 0.0f, 0.0f, 1.0f}, {0.7f, 0.6f, 0.6f, 1.0f}, 0.25f},
    {"white plastic", {0.0f, 0.0f, 0.0f, 1.0f}, {0.55f, 0.55f, 0.55f, 1.0f}, {0.70f, 0.70f, 0.70f, 1.0f}, 0.25f},
    {"yellow plastic", {0.0f, 0.0f, 0.0f, 1.0f}, {0.5f, 0.5f, 0.0f, 1.0f}, {0.60f, 0.60f, 0.50f, 1.0f}, 0.25f},
    {"black rubber", {0.02f, 0.02f, 0.02f, 1.0f}, {0.01f, 0.01f, 0.01f, 1.0f}, {0.4f, 0.4f, 0.4f, 1.0f}, 0.078125f},
    {"cyan rubber", {0.0f, 0.05f, 0.05f, 1.0f}, {0.4f, 0.5f, 0.5f, 1.0f}, {0.04f, 0.7f, 0.7f, 1.0f}, 0.078125f},
    {"green rubber", {0.0f, 0.05f, 0.0f, 1.0f}, {0.4f, 0.5f, 0.4f, 1.0f}, {0.04f, 0.7f, 0.04f, 1.0f}, 0.078125f},
    {"red rubber", {0.05f, 0.0f, 0.0f, 1.0f}, {0.5f, 0.4f, 0.4f, 1.0f}, {0.7f, 0.04f, 0.04f, 1.0f}, 0.078125f},
    {"white rubber", {0.05f, 0.05f, 0.05f, 1.0f}, {0.5f, 0.5f, 0.5f, 1.0f}, {0.7f, 0.7f, 0.7f, 1.0f}, 0.078125f},
    {"yellow rubber", {0.05f, 0.05f, 0.0f, 1.0f}, {0.5f, 0.5f, 0.4f, 1.0f}, {0.7f, 0.7f, 0.04f, 1.0f}, 0.078125f},
};

void sample_display(void) {
  static const GLfloat light_position[] = {0.0f, 3.0f, 3.0f, 0.0f};
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
  int i;

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 16.0, 0.0, 16.0, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);

  for (i = 0; i < 24; ++i) {
    const struct material* m = &materials[i];
    glMaterialfv(GL_FRONT, GL_AMBIENT, m->ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, m->diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, m->specular);
    glMaterialf(GL_FRONT, GL_SHININESS, m->shininess * 128.0f);
    glPushMatrix();
    glTranslatef(2.0f + 4.0f * (float)(i / 6), 14.0f - 2.5f * (float)(i % 6), 0.0f);
    sample_sphere(1.0, 32, 16);
    glPopMatrix();
  }
}

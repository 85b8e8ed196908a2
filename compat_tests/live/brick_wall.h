/* The brick wall that unlit.c and multitexture.c draw, as a light-mapped game draws its walls:
 * bricks on texture unit 0 and a light map on unit 1 (both GL_MODULATE), and three quads facing
 * +z that give both units' coordinates at every vertex with glMultiTexCoord. */
#ifndef FFL_LIVE_BRICK_WALL_H
#define FFL_LIVE_BRICK_WALL_H

#include <GL/gl.h>
#include <GL/glext.h>  /* with GL_GLEXT_PROTOTYPES, as the including program defines it first */

static void brick_wall_quads(void) {
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);
  for (int i = 0; i < 3; ++i) {
    const float x = -1.5f + (float)i, s = (float)i / 3.0f;
    glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
    glMultiTexCoord2f(GL_TEXTURE1, s, 0.0f);
    glVertex2f(x, -0.5f);
    glMultiTexCoord2f(GL_TEXTURE0, 2.0f, 0.0f);
    glMultiTexCoord2f(GL_TEXTURE1, s + 1.0f / 3.0f, 0.0f);
    glVertex2f(x + 1.0f, -0.5f);
    glMultiTexCoord2f(GL_TEXTURE0, 2.0f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE1, s + 1.0f / 3.0f, 1.0f);
    glVertex2f(x + 1.0f, 0.5f);
    glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE1, s, 1.0f);
    glVertex2f(x, 0.5f);
  }
  glEnd();
}

/* The two textures, bound on their units; unit 0 is active after. */
static void make_brick_wall_textures(GLuint textures[2]) {
  static unsigned char bricks[16 * 16 * 3], light[16 * 16];
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const int mortar = j % 4 == 0 || (i + (j / 4) % 2 * 4) % 8 == 0;
      unsigned char* b = bricks + 3 * (16 * j + i);
      b[0] = mortar ? 200 : 170;
      b[1] = mortar ? 200 : 70;
      b[2] = mortar ? 190 : 50;
      const int di = i - 8, dj = j - 8;
      const int v = 255 - 3 * (di * di + dj * dj);
      light[16 * j + i] = (unsigned char)(v < 40 ? 40 : v);
    }
  glGenTextures(2, textures);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, bricks);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, light);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE0);
}

/* GL_TEXTURE_2D on or off on both units. */
static void brick_wall_units(int on) {
  for (int unit = 1; unit >= 0; --unit) {
    glActiveTexture(GL_TEXTURE0 + unit);
    if (on) glEnable(GL_TEXTURE_2D);
    else glDisable(GL_TEXTURE_2D);
  }
}

#endif

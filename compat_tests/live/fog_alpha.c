/* Fog and the alpha test on lit primitives, which per fragment ffl's fragment shader must do
 * itself because it replaces GL's fixed fragment stage. The lighting is the same at every
 * fragment (one directional light, no specular, flat floors and walls), so that per vertex and
 * per fragment light alike and the frame can be held to Mesa's whatever the path: three floors
 * going into the distance fogged GL_LINEAR, GL_EXP and GL_EXP2 (the last mode set in a display
 * list), and two walls cut by the alpha test through a texture's alpha, one GL_GREATER and one
 * GL_LESS (set in its list). Built against freeglut and run by check_live.sh plain and with
 * libffl_gl preloaded. */
#include <GL/freeglut.h>

static GLuint mask, exp2_floor, less_wall;

static void floor_strip(float x) {
  glNormal3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  glVertex3f(x, -1.0f, 2.0f);
  glVertex3f(x + 1.2f, -1.0f, 2.0f);
  glVertex3f(x + 1.2f, -1.0f, -12.0f);
  glVertex3f(x, -1.0f, -12.0f);
  glEnd();
}

static void wall(float x) {
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(x, 0.0f, -2.0f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex3f(x + 1.6f, 0.0f, -2.0f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex3f(x + 1.6f, 1.6f, -2.0f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex3f(x, 1.6f, -2.0f);
  glEnd();
}

static void init(void) {
  static unsigned char texels[8 * 8 * 4];
  const GLfloat position[] = {0.3f, 1.0f, 0.6f, 0.0f}, diffuse[] = {0.9f, 0.7f, 0.5f, 1.0f};
  const GLfloat fog[] = {0.6f, 0.65f, 0.75f, 1.0f};
  for (int i = 0; i < 8 * 8; ++i) {
    const int x = i % 8, y = i / 8;
    texels[4 * i + 0] = (unsigned char)(120 + 16 * x);
    texels[4 * i + 1] = (unsigned char)(200 - 12 * y);
    texels[4 * i + 2] = 160;
    texels[4 * i + 3] = (x + y) % 3 == 0 ? 255 : 0; /* far from any reference in between */
  }
  glGenTextures(1, &mask);
  glBindTexture(GL_TEXTURE_2D, mask);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  exp2_floor = glGenLists(1);
  glNewList(exp2_floor, GL_COMPILE);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.12f);
  floor_strip(0.7f);
  glEndList();
  less_wall = glGenLists(1);
  glNewList(less_wall, GL_COMPILE);
  glAlphaFunc(GL_LESS, 0.5f);
  wall(0.2f);
  glEndList();

  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
  glFogfv(GL_FOG_COLOR, fog);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 14.0f);
  floor_strip(-2.1f);
  glFogi(GL_FOG_MODE, GL_EXP);
  glFogf(GL_FOG_DENSITY, 0.09f);
  floor_strip(-0.7f);
  glCallList(exp2_floor);
  glDisable(GL_FOG);

  glEnable(GL_TEXTURE_2D);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  wall(-1.8f);
  glCallList(less_wall);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / (double)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.3f, -4.0f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("fog_alpha");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

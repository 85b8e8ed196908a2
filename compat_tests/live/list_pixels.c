/* Pixels and pixel state that display lists keep, under the live libGL: two textures kept as
 * lists of glTexImage2D, as GL 1.0 programs kept them before texture objects (both in texture
 * 0), each compiled under its own pixel-store layout (row length, skips and alignment; byte
 * swapping) and one patched by glTexSubImage2D; an image drawn by glDrawPixels under a pixel
 * zoom and a red scale that its list sets and puts back; and a sphere drawn with a logic op
 * that its list turns on and off. After compiling, the program puts the pixel store back to
 * GL's defaults and overwrites its arrays: GL copied them when the lists were compiled. A call
 * run when its list was compiled instead of when it is called leaves another frame than Mesa's.
 * Built against freeglut and run by check_live.sh plain and with libffl_gl preloaded. */
#include <GL/freeglut.h>
#include <string.h>

static GLuint lists;
static GLubyte checker[5][6][3];   /* a 4 x 4 image at row 1, column 1 of 6-pixel rows */
static GLushort stripes[8][8][4];  /* 8 x 8 RGBA, 16-bit big-endian components */
static GLubyte patch[2][2][3];
static GLubyte picture[8][16][3];

static GLushort big_endian(GLushort v) { return (GLushort)((v >> 8) | (v << 8)); }

static void make_images(void) {
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) {
      const int on = (x + y) & 1;
      checker[y][x][0] = (GLubyte)(on ? 240 : 40);
      checker[y][x][1] = (GLubyte)(on ? 200 : 90);
      checker[y][x][2] = (GLubyte)(on ? 60 : 220);
    }
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      stripes[y][x][0] = big_endian((GLushort)(y < 4 ? 65535 : 8000));
      stripes[y][x][1] = big_endian((GLushort)(x * 8000));
      stripes[y][x][2] = big_endian((GLushort)(30000 + y * 4000));
      stripes[y][x][3] = big_endian(65535);
    }
  memset(patch, 255, sizeof patch);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      picture[y][x][0] = (GLubyte)(x * 16);
      picture[y][x][1] = (GLubyte)(y * 32);
      picture[y][x][2] = (GLubyte)(((x / 4 + y / 2) & 1) ? 255 : 0);
    }
}

static void init(void) {
  const GLfloat position[] = {1.0f, 2.0f, 3.0f, 1.0f}, white[] = {1, 1, 1, 1};
  glClearColor(0.25f, 0.3f, 0.35f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  make_images();

  lists = glGenLists(4);
  /* The checker: 4 x 4 out of rows of 6 pixels, one row and one pixel in, 2-byte rows. */
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 6);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glNewList(lists, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  glEndList();
  /* The stripes, their bytes swapped, and a white patch at (5, 1). */
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glNewList(lists + 1, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_SHORT, stripes);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE); /* not compiled: it runs now */
  glTexSubImage2D(GL_TEXTURE_2D, 0, 5, 1, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, patch);
  glEndList();
  /* The picture, twice its size, its red halved. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glNewList(lists + 2, GL_COMPILE);
  glPixelZoom(2.0f, 2.0f);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glDisable(GL_LIGHTING);
  glRasterPos3f(-0.6f, -1.7f, 0.0f);
  glDrawPixels(16, 8, GL_RGB, GL_UNSIGNED_BYTE, picture);
  glEnable(GL_LIGHTING);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelZoom(1.0f, 1.0f);
  glEndList();
  /* A sphere drawn with GL_XOR over what is behind it. */
  glNewList(lists + 3, GL_COMPILE);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glPushMatrix();
  glTranslatef(1.6f, 0.3f, 0.0f);
  glutSolidSphere(0.6, 24, 16);
  glPopMatrix();
  glLogicOp(GL_COPY);
  glDisable(GL_COLOR_LOGIC_OP);
  glEndList();

  /* GL copied the pixels when it compiled the lists: neither the store nor the arrays matter now. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  memset(checker, 0, sizeof checker);
  memset(stripes, 0, sizeof stripes);
  memset(picture, 0, sizeof picture);
}

static void quad(float x) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glTexCoord2f(0, 0);
  glVertex3f(x - 0.7f, -0.4f, 0.0f);
  glTexCoord2f(1, 0);
  glVertex3f(x + 0.7f, -0.4f, 0.0f);
  glTexCoord2f(1, 1);
  glVertex3f(x + 0.7f, 1.0f, 0.0f);
  glTexCoord2f(0, 1);
  glVertex3f(x - 0.7f, 1.0f, 0.0f);
  glEnd();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glCallList(lists);
  quad(-1.8f);
  glCallList(lists + 1);
  quad(-0.2f);
  glDisable(GL_TEXTURE_2D);
  glCallList(lists + 2);
  glPushMatrix();
  glTranslatef(1.6f, 0.3f, -1.0f);
  glutSolidCube(0.9);
  glPopMatrix();
  glCallList(lists + 3);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("list_pixels");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

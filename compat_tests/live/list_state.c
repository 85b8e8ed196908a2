/* Driver state that display lists set around their own draws, under the live libGL: the colour
 * mask, the depth range, the stencil test, the line and polygon stipples, the blend colour and
 * equation. Each list sets the state, draws, and puts it back, so that a call run when the list
 * was compiled instead of when it is called leaves the list's draws under the state put back,
 * and the frame differs from Mesa's. A last list draws bitmaps at a raster position that its
 * own glTranslatef moves, unpacked as they were when it was compiled (and GLUT's bitmap text).
 * Built against freeglut and run by check_live.sh plain and with libffl_gl preloaded. */
#include <GL/freeglut.h>

static GLuint lists;

static void at(float x, float y, float z) {
  glPushMatrix();
  glTranslatef(x, y, z);
}

static void init(void) {
  const GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f}, white[] = {1, 1, 1, 1};
  GLubyte checker[128], solid[128];
  for (int i = 0; i < 128; ++i) {
    checker[i] = (GLubyte)((i / 4) % 2 ? 0xCC : 0x33);
    solid[i] = 0xFF;
  }
  glClearColor(0.3f, 0.35f, 0.45f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);

  lists = glGenLists(7);
  /* Green masked off. */
  glNewList(lists, GL_COMPILE);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  at(-2.4f, 1.2f, 0.0f);
  glutSolidSphere(0.7, 24, 16);
  glPopMatrix();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEndList();
  /* A sphere behind the one drawn before the list, brought in front by its depth range. */
  glNewList(lists + 1, GL_COMPILE);
  glDepthRange(0.0, 0.2);
  at(0.4f, 1.0f, -1.0f);
  glutSolidSphere(0.6, 24, 16);
  glPopMatrix();
  glDepthRange(0.0, 1.0);
  glEndList();
  /* A cube with a hole: a sphere writes 1 into the stencil only, and the cube is drawn where
   * the stencil is not 1. */
  glNewList(lists + 2, GL_COMPILE);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  at(2.4f, 1.2f, 0.5f);
  glutSolidSphere(0.45, 20, 14);
  glPopMatrix();
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  at(2.4f, 1.2f, 0.0f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glutSolidCube(1.2);
  glPopMatrix();
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glDisable(GL_STENCIL_TEST);
  glEndList();
  /* A stippled wire torus. */
  glNewList(lists + 3, GL_COMPILE);
  glLineStipple(3, 0xAAAA);
  glEnable(GL_LINE_STIPPLE);
  at(-2.4f, -1.2f, 0.0f);
  glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
  glutWireTorus(0.25, 0.6, 10, 18);
  glPopMatrix();
  glDisable(GL_LINE_STIPPLE);
  glLineStipple(1, 0xFFFF);
  glEndList();
  /* A sphere blended by a constant colour, then one by the minimum of it and the background. */
  glNewList(lists + 4, GL_COMPILE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_CONSTANT_COLOR, GL_ZERO);
  glBlendColor(0.3f, 1.0f, 0.6f, 1.0f);
  at(0.0f, -1.2f, 0.0f);
  glutSolidSphere(0.55, 24, 16);
  glPopMatrix();
  glBlendColor(1.0f, 1.0f, 1.0f, 1.0f);
  glBlendFunc(GL_ONE, GL_ONE);
  glBlendEquation(GL_MIN);
  at(1.2f, -1.2f, 0.0f);
  glutSolidSphere(0.45, 24, 16);
  glPopMatrix();
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ZERO);
  glDisable(GL_BLEND);
  glEndList();
  /* A sphere under a polygon stipple, which the list then makes solid again. */
  glNewList(lists + 5, GL_COMPILE);
  glPolygonStipple(checker);
  glEnable(GL_POLYGON_STIPPLE);
  at(2.5f, -1.2f, 0.0f);
  glutSolidSphere(0.6, 24, 16);
  glPopMatrix();
  glDisable(GL_POLYGON_STIPPLE);
  glPolygonStipple(solid);
  glEndList();
  /* Bitmaps of 16 x 8 pixels, two bytes a row: compiled with rows packed to one byte, drawn
   * after the program has set rows of four bytes again. */
  GLubyte arrow[16];
  for (int r = 0; r < 8; ++r) {
    arrow[2 * r] = (GLubyte)(0xFF >> r);
    arrow[2 * r + 1] = (GLubyte)(0x0F << (r % 4));
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glNewList(lists + 6, GL_COMPILE);
  glTranslatef(0.6f, 0.0f, 0.0f);
  glRasterPos3f(-3.6f, -2.4f, 0.0f);
  for (int i = 0; i < 3; ++i) glBitmap(16, 8, 0.0f, 0.0f, 20.0f, 2.0f, arrow);
  glutBitmapString(GLUT_BITMAP_8_BY_13, (const unsigned char*)"ffl");
  glTranslatef(-0.6f, 0.0f, 0.0f);
  glEndList();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glCallList(lists);
  at(0.0f, 1.2f, 0.0f); /* in front of the next list's sphere, which its depth range brings forward */
  glutSolidSphere(0.6, 24, 16);
  glPopMatrix();
  for (GLuint i = 1; i < 7; ++i) glCallList(lists + i);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -8.0f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(320, 240);
  glutCreateWindow("list_state");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

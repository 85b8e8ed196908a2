/* A textured, lit GLUT program for the live libGL in a compatibility context, where GL's fixed
 * fragment stage textures what ffl's vertex stage lights: a checkerboard on texture unit 0 in
 * GL_MODULATE over a quad with a glTexCoord per vertex (immediate mode), and stripes over
 * freeglut's teapot (a texture-coordinate array) with a scaled texture matrix. The teapot is in a
 * display list that binds the stripes and then the checkerboard again, which GL runs when the
 * list is called. Built against freeglut and run by check_live.sh plain and with libffl_gl
 * preloaded. */
#include <GL/freeglut.h>

static GLuint textures[2], teapot;

static void init(void) {
  static unsigned char texels[16 * 16 * 3], stripes[16 * 16 * 3];
  const GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f}, white[] = {1, 1, 1, 1};
  for (int i = 0; i < 16 * 16; ++i) {
    const int dark = ((i % 16) / 2 + (i / 16) / 2) % 2;
    texels[3 * i + 0] = dark ? 40 : 255;
    texels[3 * i + 1] = dark ? 120 : 230;
    texels[3 * i + 2] = dark ? 60 : 140;
    stripes[3 * i + 0] = (i % 16) / 4 % 2 ? 230 : 90;
    stripes[3 * i + 1] = 60;
    stripes[3 * i + 2] = (i % 16) / 4 % 2 ? 40 : 220;
  }
  glGenTextures(2, textures);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int t = 1; t >= 0; --t) {
    glBindTexture(GL_TEXTURE_2D, textures[t]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, t ? stripes : texels);
  }
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  teapot = glGenLists(1);
  glNewList(teapot, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glFrontFace(GL_CW); /* freeglut's teapot winds clockwise */
  glutSolidTeapot(1.0);
  glFrontFace(GL_CCW);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glEndList();
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glPushMatrix();
  glTranslatef(0.0f, -1.2f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(-2.5f, -1.0f, 0.0f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex3f(2.5f, -1.0f, 0.0f);
  glTexCoord2f(1.0f, 0.5f);
  glVertex3f(2.5f, 1.0f, 0.0f);
  glTexCoord2f(0.0f, 0.5f);
  glVertex3f(-2.5f, 1.0f, 0.0f);
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_TEXTURE);
  glScalef(3.0f, 3.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glTranslatef(0.0f, 0.4f, 0.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glCallList(teapot);
  glPopMatrix();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -7.0f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("textured");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

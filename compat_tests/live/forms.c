/* The other argument types of the immediate-mode calls, as old programs make them: vertices
 * as shorts and ints, colours as bytes, shorts, ints and their unsigned forms (which GL maps
 * onto [0, 1] or [-1, 1] by its table 2.9), texture coordinates of every type (glMultiTexCoord
 * for unit 0 among them), and glRect,
 * lit with colour material and textured, in immediate mode and from a display list; then a
 * 2D overlay in integer pixel coordinates with lighting off. A call that the live libGL left
 * to the driver inside ffl's glBegin/glEnd would lose its vertex or colour, and the frame
 * would differ from Mesa's. Built against freeglut and run by check_live.sh plain and with
 * libffl_gl preloaded. */
#include <GL/freeglut.h>

static GLuint list;

/* A strip of quads in integer coordinates (hundredths, scaled down by the modelview), each
 * vertex with a colour of another type. */
static void integer_strip(void) {
  static const GLshort corner[2] = {-100, -60};
  static const GLint far_corner[3] = {100, 60, 0};
  static const GLbyte normal[3] = {0, 30, 120};
  static const GLushort cyan[3] = {0, 60000, 50000};
  static const GLint olive[4] = {1500000000, 1400000000, 200000000, 2147483647};
  static const GLuint pinkish[4] = {4000000000u, 1500000000u, 3000000000u, 4294967295u};
  glBegin(GL_QUAD_STRIP);
  glNormal3bv(normal);
  glColor3b(120, 20, 10);
  glTexCoord2s(0, 0);
  glVertex2sv(corner);
  glColor4s(30000, 28000, 2000, 32767);
  glTexCoord2i(0, 1);
  glVertex3s(-100, 60, 0);
  glColor3usv(cyan);
  glTexCoord3d(1.0, 0.0, 0.0);
  glVertex3i(0, -60, 10);
  glColor4iv(olive);
  glTexCoord4s(1, 1, 0, 1);
  glVertex4i(0, 60, 10, 1);
  glColor4uiv(pinkish);
  glTexCoord1i(2);
  glVertex2i(100, -60);
  glColor3ui(1000000000u, 3000000000u, 4000000000u);
  glTexCoord2dv((const GLdouble[]){2.0, 1.0});
  glVertex3iv(far_corner);
  glEnd();
}

static void init(void) {
  const GLfloat position[] = {-1.0f, 1.5f, 2.5f, 1.0f}, grey[] = {0.6f, 0.6f, 0.6f, 1.0f}, white[] = {1, 1, 1, 1};
  GLubyte texels[8][8][3];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const GLubyte v = (GLubyte)(((x ^ y) & 1) ? 255 : 150);
      texels[y][x][0] = v;
      texels[y][x][1] = v;
      texels[y][x][2] = (GLubyte)(255 - v / 2);
    }
  glClearColor(0.2f, 0.25f, 0.3f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, grey);
  glMaterialfv(GL_FRONT, GL_SPECULAR, grey);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE); /* the strips are scaled down to hundredths, their normals up */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  /* The same strip and rectangles of every type, compiled. */
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPushMatrix();
  glScalef(0.01f, 0.01f, 0.01f);
  integer_strip();
  glPopMatrix();
  glNormal3s(0, 0, 32767);
  glColor3s(20000, 9000, 30000);
  glRecti(-1, -2, 0, -1);
  glColor4b(10, 100, 60, 127);
  glRectsv((const GLshort[]){0, -2}, (const GLshort[]){1, -1});
  glEndList();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glPushMatrix();
  glTranslatef(-1.2f, 0.8f, 0.0f);
  glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.01f, 0.01f, 0.01f);
  integer_strip();
  glPopMatrix();
  /* A quad whose unit 0 coordinates come by glMultiTexCoord (unit 1's, off, go to the driver). */
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glColor3f(0.9f, 0.8f, 0.7f);
  glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
  glMultiTexCoord2f(GL_TEXTURE1, 5.0f, 5.0f);
  glVertex2f(-0.6f, 1.6f);
  glMultiTexCoord2sARB(GL_TEXTURE0_ARB, 3, 0);
  glVertex2f(0.6f, 1.6f);
  glMultiTexCoord3dv(GL_TEXTURE0, (const GLdouble[]){3.0, 2.0, 0.0});
  glVertex2f(0.6f, 2.3f);
  glMultiTexCoord4iARB(GL_TEXTURE0_ARB, 0, 2, 0, 1);
  glVertex2f(-0.6f, 2.3f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glPushMatrix();
  glTranslatef(1.2f, 0.8f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glCallList(list);
  glPopMatrix();
  /* Rectangles of the remaining types in immediate mode, one turned to the light. */
  glNormal3i(0, 0, 2147483647);
  glColor3ub(200, 120, 40);
  glRectf(-2.2f, -1.6f, -1.2f, -0.6f);
  glColor3us(10000, 50000, 20000);
  glRectd(-1.0, -1.6, 0.0, -0.6);
  glPushMatrix();
  glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
  glColor4ui(3000000000u, 3000000000u, 1000000000u, 4294967295u);
  glRectiv((const GLint[]){0, -2}, (const GLint[]){1, -1});
  glPopMatrix();
  glColor3i(2000000000, 300000000, 1000000000);
  glRectfv((const GLfloat[]){1.2f, -1.6f}, (const GLfloat[]){2.2f, -0.6f});
  /* The overlay: pixel coordinates, lighting off. */
  glDisable(GL_LIGHTING);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, 320, 0, 240, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glColor4us(65535, 65535, 0, 65535);
  glBegin(GL_LINE_LOOP);
  glVertex2i(4, 4);
  glVertex2s(316, 4);
  glVertex2i(316, 236);
  glVertex2s(4, 236);
  glEnd();
  glColor3b(127, 0, 127);
  glRects(10, 220, 40, 230);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_LIGHTING);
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
  glutCreateWindow("forms");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

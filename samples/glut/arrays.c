/* Vertex arrays as GL 1.1 programs used them: a torus from separate arrays (float positions,
 * short normals, unsigned-byte colours under colour material) drawn by glDrawElements, a cube
 * from glInterleavedArrays(GL_N3F_V3F) drawn by glDrawArrays, a floor of short positions
 * drawn element by element with glArrayElement, and a display list compiled from a
 * glDrawArrays whose array is changed after compiling (the list keeps the old data).
 * glPushClientAttrib and glPopClientAttrib keep the client state of each part apart. An
 * ordinary GLUT program. */
#include <math.h>

#include <GL/glut.h>

#define RINGS 24
#define SIDES 12

static GLfloat torus_positions[(RINGS + 1) * (SIDES + 1)][3];
static GLshort torus_normals[(RINGS + 1) * (SIDES + 1)][3];
static GLubyte torus_colors[(RINGS + 1) * (SIDES + 1)][4];
static GLushort torus_strip[RINGS][2 * (SIDES + 1)];
static GLuint marker_list;

static void build_torus(void) {
  const float pi = 3.14159265f;
  int r, s;
  for (r = 0; r <= RINGS; ++r)
    for (s = 0; s <= SIDES; ++s) {
      const float u = 2.0f * pi * (float)r / RINGS, v = 2.0f * pi * (float)s / SIDES;
      const int i = r * (SIDES + 1) + s;
      torus_positions[i][0] = (1.0f + 0.4f * cosf(v)) * cosf(u);
      torus_positions[i][1] = (1.0f + 0.4f * cosf(v)) * sinf(u);
      torus_positions[i][2] = 0.4f * sinf(v);
      torus_normals[i][0] = (GLshort)lrintf(32767.0f * cosf(v) * cosf(u));
      torus_normals[i][1] = (GLshort)lrintf(32767.0f * cosf(v) * sinf(u));
      torus_normals[i][2] = (GLshort)lrintf(32767.0f * sinf(v));
      torus_colors[i][0] = (GLubyte)(128 + 127 * cosf(u));
      torus_colors[i][1] = (GLubyte)(128 + 127 * sinf(u));
      torus_colors[i][2] = 200;
      torus_colors[i][3] = 255;
    }
  for (r = 0; r < RINGS; ++r)
    for (s = 0; s <= SIDES; ++s) {
      torus_strip[r][2 * s] = (GLushort)((r + 1) * (SIDES + 1) + s);
      torus_strip[r][2 * s + 1] = (GLushort)(r * (SIDES + 1) + s);
    }
}

static void draw_torus(void) {
  int r;
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, torus_positions);
  glNormalPointer(GL_SHORT, 0, torus_normals);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, torus_colors);
  glEnable(GL_COLOR_MATERIAL);
  for (r = 0; r < RINGS; ++r) glDrawElements(GL_QUAD_STRIP, 2 * (SIDES + 1), GL_UNSIGNED_SHORT, torus_strip[r]);
  glDisable(GL_COLOR_MATERIAL);
  glPopClientAttrib();
}

static void draw_cube(void) {
  static const GLfloat faces[] = {
      0, 0, 1, -1, -1, 1,   0, 0, 1, 1, -1, 1,    0, 0, 1, 1, 1, 1,     0, 0, 1, -1, 1, 1,
      0, 0, -1, -1, -1, -1, 0, 0, -1, -1, 1, -1,  0, 0, -1, 1, 1, -1,   0, 0, -1, 1, -1, -1,
      1, 0, 0, 1, -1, -1,   1, 0, 0, 1, 1, -1,    1, 0, 0, 1, 1, 1,     1, 0, 0, 1, -1, 1,
      -1, 0, 0, -1, -1, -1, -1, 0, 0, -1, -1, 1,  -1, 0, 0, -1, 1, 1,   -1, 0, 0, -1, 1, -1,
      0, 1, 0, -1, 1, -1,   0, 1, 0, -1, 1, 1,    0, 1, 0, 1, 1, 1,     0, 1, 0, 1, 1, -1,
      0, -1, 0, -1, -1, -1, 0, -1, 0, 1, -1, -1,  0, -1, 0, 1, -1, 1,   0, -1, 0, -1, -1, 1};
  static const GLfloat gold[] = {0.8f, 0.6f, 0.2f, 1.0f};
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glInterleavedArrays(GL_N3F_V3F, 0, faces);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
  glDrawArrays(GL_QUADS, 0, 24);
  glPopClientAttrib();
}

static void draw_floor(void) {
  static const GLshort corners[] = {-4, -4, 4, -4, 4, 4, -4, 4};
  static const GLfloat grey[] = {0.5f, 0.5f, 0.55f, 1.0f};
  int i;
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_SHORT, 0, corners);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);
  for (i = 0; i < 4; ++i) glArrayElement(i);
  glEnd();
  glPopClientAttrib();
}

static void make_marker(void) {
  GLfloat triangle[] = {0.0f, 0.6f, 0.0f, -0.5f, -0.3f, 0.0f, 0.5f, -0.3f, 0.0f};
  marker_list = glGenLists(1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, triangle);
  glNewList(marker_list, GL_COMPILE);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEndList();
  triangle[1] = -5.0f; /* the list keeps what it compiled */
  glDisableClientState(GL_VERTEX_ARRAY);
}

static void display(void) {
  static const GLfloat red[] = {0.9f, 0.2f, 0.2f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(0.0f, 0.0f, -2.0f);
  draw_floor();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-1.6f, 0.6f, 0.0f);
  glRotatef(40.0f, 1.0f, 0.3f, 0.0f);
  draw_torus();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.8f, 0.5f, 0.0f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glScalef(0.7f, 0.7f, 0.7f);
  draw_cube();
  glPopMatrix();
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glPushMatrix();
  glTranslatef(-1.0f, -2.0f, 0.5f);
  glCallList(marker_list);
  glTranslatef(2.0f, 0.0f, 0.0f);
  glCallList(marker_list);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -8.0f);
  glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {-2.0f, 3.0f, 5.0f, 1.0f}, specular[] = {0.5f, 0.5f, 0.5f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("arrays");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
  glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
  build_torus();
  make_marker();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

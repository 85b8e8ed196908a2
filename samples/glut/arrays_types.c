/* Vertex arrays of the pointer types arrays.c leaves out, and the draws and attribute stacks
 * around them: GL_BYTE and GL_INT normals, GL_DOUBLE and GL_INT positions, GL_FLOAT and
 * GL_UNSIGNED_SHORT colours under colour material, glDrawRangeElements, glMultiDrawArrays,
 * glInterleavedArrays(GL_C4F_N3F_V3F), glPushClientAttrib around a change of arrays and
 * glPushAttrib around a change of lighting. An ordinary GLUT program. */
#define GL_GLEXT_PROTOTYPES 1 /* glMultiDrawArrays and glDrawRangeElements are GL 1.4 and 1.2 */
#include <GL/glut.h>

static const GLdouble fan_positions[] = {0, 0, 0, 1, 0, 0, 0.7, 0.7, 0, 0, 1, 0, -0.7, 0.7, 0, -1, 0, 0};
static const GLbyte fan_normals[] = {0, 0, 127, 40, 0, 120, 30, 30, 120, 0, 40, 120, -30, 30, 120, -40, 0, 120};
static const GLfloat fan_colors[] = {1, 1, 1, 0.9f, 0.2f, 0.2f, 0.9f, 0.9f, 0.2f, 0.2f, 0.9f, 0.2f, 0.2f, 0.9f, 0.9f, 0.2f, 0.2f, 0.9f};
static const GLint grid_positions[] = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0, 0, 2, 0, 1, 2, 0, 2, 2, 0};
static const GLint grid_normals[] = {0, 0, 2147483647, 300000000, 0, 2147483647, 600000000, 0, 2147483647,
                                     0, 300000000, 2147483647, 300000000, 300000000, 2147483647, 600000000, 300000000, 2147483647,
                                     0, 600000000, 2147483647, 300000000, 600000000, 2147483647, 600000000, 600000000, 2147483647};
static const GLushort grid_colors[] = {65535, 20000, 20000, 20000, 65535, 20000, 20000, 20000, 65535,
                                       65535, 65535, 20000, 65535, 20000, 65535, 20000, 65535, 65535,
                                       40000, 40000, 40000, 65535, 40000, 0, 0, 40000, 65535};
static const GLuint grid_quads[] = {0, 1, 4, 3, 1, 2, 5, 4, 3, 4, 7, 6, 4, 5, 8, 7};
static const GLfloat interleaved[] = {
    1, 0.5f, 0, 1, 0, 0, 1, -0.5f, -0.5f, 0,  1, 0.5f, 0, 1, 0, 0, 1, 0.5f, -0.5f, 0,  0.5f, 1, 0, 1, 0, 0.3f, 1, 0, 0.5f, 0,
    0.2f, 0.6f, 1, 1, 0.3f, 0, 1, 0.6f, -0.5f, 0,  0.2f, 0.6f, 1, 1, 0.3f, 0, 1, 1.2f, 0.0f, 0,  0.9f, 0.3f, 0.6f, 1, 0.3f, 0.3f, 1, 1.0f, 0.6f, 0};

static void display(void) {
  static const GLint firsts[] = {0, 3};
  static const GLsizei counts[] = {3, 3};
  static const GLfloat dim[] = {0.3f, 0.3f, 0.3f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  glPushMatrix(); /* a fan: double positions, byte normals, float colours */
  glTranslatef(-2.0f, 0.3f, 0.0f);
  glVertexPointer(3, GL_DOUBLE, 0, fan_positions);
  glNormalPointer(GL_BYTE, 0, fan_normals);
  glColorPointer(3, GL_FLOAT, 0, fan_colors);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
  glPopMatrix();

  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT); /* a grid: int positions and normals, ushort colours */
  glPushMatrix();
  glTranslatef(-0.6f, -1.6f, 0.0f);
  glScalef(0.6f, 0.6f, 0.6f);
  glVertexPointer(3, GL_INT, 0, grid_positions);
  glNormalPointer(GL_INT, 0, grid_normals);
  glColorPointer(3, GL_UNSIGNED_SHORT, 0, grid_colors);
  glDrawRangeElements(GL_QUADS, 0, 8, 16, GL_UNSIGNED_INT, grid_quads);
  glPopMatrix();
  glPopClientAttrib();

  glPushMatrix(); /* the fan's arrays again, as two triangles by glMultiDrawArrays */
  glTranslatef(1.6f, 0.8f, 0.0f);
  glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 2);
  glPopMatrix();

  glPushAttrib(GL_LIGHTING_BIT); /* dimmer light for the interleaved triangles only */
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dim);
  glPushMatrix();
  glTranslatef(1.0f, -1.4f, 0.0f);
  glInterleavedArrays(GL_C4F_N3F_V3F, 0, interleaved);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glPopMatrix();
  glPopAttrib();
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {1.0f, 1.0f, 3.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("arrays_types");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

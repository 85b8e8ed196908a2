/* Unlit drawing between lit drawing, with the attributes that only GL's fixed function keeps:
 * a wall with a base texture on unit 0 and a light map on unit 1, each vertex with both units'
 * coordinates (glMultiTexCoord, a game's way), in immediate mode and again from a display list;
 * quads with a secondary colour added by GL_COLOR_SUM and fogged by their own fog coordinates
 * (GL_FOG_COORD_SRC); a polygon outlined with some edges hidden by glEdgeFlag; a Bezier curve
 * and a colour-mapped patch evaluated point by point with glEvalCoord inside glBegin, as the red
 * book draws curves; unlit vertex arrays, freeglut's wire sphere and a strip of glArrayElement
 * calls with a colour array; and a lit teapot drawn between them. Built against freeglut and run by check_live.sh plain and with
 * libffl_gl preloaded. */
#define GL_GLEXT_PROTOTYPES
#include <GL/freeglut.h>
#include <GL/glext.h>

#include "brick_wall.h"

static GLuint textures[2], wall;

static void init(void) {
  const GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f}, white[] = {1, 1, 1, 1};
  make_brick_wall_textures(textures);

  wall = glGenLists(1);
  glNewList(wall, GL_COMPILE);
  brick_wall_quads();
  glEndList();

  glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  const GLfloat fog[] = {0.5f, 0.6f, 0.7f, 1.0f};
  glFogfv(GL_FOG_COLOR, fog);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 1.0f);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  brick_wall_units(1);
  glPushMatrix();
  glTranslatef(0.0f, 1.4f, 0.0f);
  brick_wall_quads();
  glTranslatef(0.0f, -1.1f, 0.0f);
  glCallList(wall);
  glPopMatrix();
  brick_wall_units(0);

  /* Lit, by ffl, between the unlit draws. */
  glEnable(GL_LIGHTING);
  glPushMatrix();
  glTranslatef(1.3f, -1.2f, 0.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glFrontFace(GL_CW); /* freeglut's teapot winds clockwise */
  glutSolidTeapot(0.5);
  glFrontFace(GL_CCW);
  glPopMatrix();
  glDisable(GL_LIGHTING);

  /* A secondary colour summed in, and fog by each vertex's own coordinate. */
  glEnable(GL_COLOR_SUM);
  glEnable(GL_FOG);
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.3f, 0.6f);
  glSecondaryColor3f(0.5f, 0.1f, 0.0f);
  glFogCoordf(0.0f);
  glVertex2f(-2.2f, -2.0f);
  glFogCoordf(0.3f);
  glVertex2f(-0.8f, -2.0f);
  glSecondaryColor3f(0.0f, 0.4f, 0.1f);
  glFogCoordf(0.9f);
  glVertex2f(-0.8f, -0.8f);
  glFogCoordf(0.5f);
  glVertex2f(-2.2f, -0.8f);
  glEnd();
  glDisable(GL_FOG);
  glDisable(GL_COLOR_SUM);

  /* A pentagon's outline with two edges hidden. */
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1.0f, 0.9f, 0.3f);
  glBegin(GL_POLYGON);
  glEdgeFlag(GL_TRUE);
  glVertex2f(-0.4f, -2.0f);
  glVertex2f(0.4f, -2.0f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(0.6f, -1.3f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(0.0f, -0.9f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(-0.6f, -1.3f);
  glEnd();
  glEdgeFlag(GL_TRUE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  /* Evaluated inside glBegin: a curve of 30 segments, and a patch whose colours come from a map. */
  static const GLfloat curve[4][3] = {{1.0f, -2.1f, 0.0f}, {1.3f, -0.3f, 0.0f}, {2.4f, -2.6f, 0.0f}, {2.6f, -0.9f, 0.0f}};
  static const GLfloat patch[2][2][3] = {{{-2.4f, 0.7f, 0.5f}, {-1.6f, 0.7f, 0.5f}}, {{-2.4f, 1.5f, 0.5f}, {-1.6f, 1.5f, 0.5f}}};
  static const GLfloat colours[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glColor3f(0.4f, 1.0f, 0.9f);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= 30; ++i) glEvalCoord1f((GLfloat)i / 30.0f);
  glEnd();
  glDisable(GL_MAP1_VERTEX_3);
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, 0.0f, 1.0f, 6, 2, &patch[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 8, 2, &colours[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  for (int j = 0; j < 4; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 4; ++i) {
      glEvalCoord2f((GLfloat)i / 4.0f, (GLfloat)j / 4.0f);
      glEvalCoord2f((GLfloat)i / 4.0f, (GLfloat)(j + 1) / 4.0f);
    }
    glEnd();
  }
  glDisable(GL_MAP2_VERTEX_3);
  glDisable(GL_MAP2_COLOR_4);

  /* Unlit arrays: freeglut's wire sphere (its own arrays), and glArrayElement inside glBegin. */
  static const GLfloat strip[6][3] = {{1.8f, -0.2f, 0.5f}, {1.8f, 0.4f, 0.5f}, {2.3f, -0.2f, 0.5f},
                                      {2.3f, 0.5f, 0.5f},  {2.8f, -0.2f, 0.5f}, {2.8f, 0.4f, 0.5f}};
  static const GLubyte strip_colours[6][3] = {{255, 60, 0}, {255, 200, 0}, {0, 200, 80}, {0, 120, 255}, {200, 0, 255}, {255, 255, 255}};
  glColor3f(0.7f, 0.7f, 0.2f);
  glPushMatrix();
  glTranslatef(2.2f, 1.3f, 0.0f);
  glutWireSphere(0.5, 12, 8);
  glPopMatrix();
  glVertexPointer(3, GL_FLOAT, 0, strip);
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, strip_colours);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 6; ++i) glArrayElement(i);
  glEnd();
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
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
  glutCreateWindow("unlit");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

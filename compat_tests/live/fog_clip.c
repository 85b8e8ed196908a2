/* Fog, a user clip plane and two-sided lighting under the live libGL in a compatibility context,
 * where GL's fixed fragment stage reads only some of the vertex outputs ffl writes: the fog
 * coordinate under GL_FOG, gl_ClipVertex under a clip plane, the back colours under two-sided
 * lighting. Each is switched on and off within the frame (glEnable, glPushAttrib and glPopAttrib,
 * and inside a display list) so that ffl must follow the driver's enables from draw to draw.
 * Built against freeglut and run by check_live.sh plain and with libffl_gl preloaded. */
#include <GL/freeglut.h>

static GLuint clipped_torus;

static void init(void) {
  const GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f}, white[] = {1, 1, 1, 1};
  const GLfloat fog_color[] = {0.5f, 0.55f, 0.6f, 1.0f}, back[] = {0.9f, 0.3f, 0.2f, 1.0f};
  const GLdouble plane[] = {1.0, -0.4, 0.0, 0.2};
  glClearColor(0.5f, 0.55f, 0.6f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 5.0f);
  glFogf(GL_FOG_END, 10.0f);
  glFogfv(GL_FOG_COLOR, fog_color);
  /* A torus cut open by a clip plane, with its inside lit from the back: the list turns the
   * plane and two-sided lighting on, and its glPopAttrib turns both off again. */
  clipped_torus = glGenLists(1);
  glNewList(clipped_torus, GL_COMPILE);
  glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT);
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glutSolidTorus(0.35, 0.9, 24, 32);
  glPopAttrib();
  glEndList();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  /* Fogged spheres going away from the eye, then one without fog. */
  glEnable(GL_FOG);
  for (int i = 0; i < 4; ++i) {
    glPushMatrix();
    glTranslatef(-2.2f + 1.1f * (float)i, 1.1f, -1.5f * (float)i);
    glutSolidSphere(0.5, 20, 14);
    glPopMatrix();
  }
  glDisable(GL_FOG);
  glPushMatrix();
  glTranslatef(2.3f, 1.1f, 0.0f);
  glutSolidSphere(0.5, 20, 14);
  glPopMatrix();
  /* The clipped torus, fogged, then a sphere after the list's glPopAttrib: neither clipped nor
   * two-sided. */
  glEnable(GL_FOG);
  glPushMatrix();
  glTranslatef(-1.0f, -1.0f, -2.0f);
  glRotatef(60.0f, 1.0f, 0.3f, 0.0f);
  glCallList(clipped_torus);
  glPopMatrix();
  glDisable(GL_FOG);
  glPushMatrix();
  glTranslatef(1.6f, -1.0f, 0.0f);
  glutSolidSphere(0.6, 20, 14);
  glPopMatrix();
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
  glutCreateWindow("fog_clip");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

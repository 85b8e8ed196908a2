/* Three spotlights over a floor and a folded card: the floor is one display list called through
 * glCallLists and glListBase, the lights are set each frame under the view with their cones,
 * exponents and attenuation; two-sided lighting shows the card's back, with its own back
 * material and separate specular. An ordinary GLUT program. */
#include <GL/glut.h>

static GLuint lists;

static void spot(GLenum light, const GLfloat* position, const GLfloat* color, float cutoff) {
  static const GLfloat down[] = {0.0f, -1.0f, -0.2f};
  glLightfv(light, GL_POSITION, position);
  glLightfv(light, GL_SPOT_DIRECTION, down);
  glLightfv(light, GL_DIFFUSE, color);
  glLightfv(light, GL_SPECULAR, color);
  glLightf(light, GL_SPOT_CUTOFF, cutoff);
  glLightf(light, GL_SPOT_EXPONENT, 6.0f);
  glLightf(light, GL_QUADRATIC_ATTENUATION, 0.02f);
  glEnable(light);
}

static void make_lists(void) {
  int i, j;
  lists = glGenLists(2);
  glNewList(lists, GL_COMPILE); /* the floor */
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (i = 0; i < 24; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= 24; ++j) {
      glVertex3f(-6.0f + 0.5f * (float)j, 0.0f, -6.0f + 0.5f * (float)(i + 1));
      glVertex3f(-6.0f + 0.5f * (float)j, 0.0f, -6.0f + 0.5f * (float)i);
    }
    glEnd();
  }
  glEndList();
  glNewList(lists + 1, GL_COMPILE); /* the card, folded, seen from both sides */
  glBegin(GL_TRIANGLE_STRIP);
  glNormal3f(-0.5f, 0.0f, 0.87f);
  glVertex3f(-1.5f, 0.0f, 0.0f);
  glVertex3f(-1.5f, 2.0f, 0.0f);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(0.0f, 0.0f, 0.8f);
  glVertex3f(0.0f, 2.0f, 0.8f);
  glNormal3f(0.5f, 0.0f, 0.87f);
  glVertex3f(1.5f, 0.0f, 0.0f);
  glVertex3f(1.5f, 2.0f, 0.0f);
  glEnd();
  glEndList();
}

static void display(void) {
  static const GLfloat p0[] = {-2.5f, 4.0f, 1.0f, 1.0f}, c0[] = {1.0f, 0.4f, 0.3f, 1.0f};
  static const GLfloat p1[] = {2.5f, 4.0f, 1.0f, 1.0f}, c1[] = {0.3f, 1.0f, 0.4f, 1.0f};
  static const GLfloat p2[] = {0.0f, 5.0f, -2.0f, 1.0f}, c2[] = {0.4f, 0.5f, 1.0f, 1.0f};
  static const GLfloat floor_color[] = {0.8f, 0.8f, 0.8f, 1.0f}, card_front[] = {0.9f, 0.9f, 0.6f, 1.0f};
  static const GLfloat card_back[] = {0.3f, 0.5f, 0.9f, 1.0f}, shine[] = {0.5f, 0.5f, 0.5f, 1.0f};
  static const GLubyte order[] = {0, 1};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, -1.5f, -12.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  spot(GL_LIGHT0, p0, c0, 35.0f);
  spot(GL_LIGHT1, p1, c1, 30.0f);
  spot(GL_LIGHT2, p2, c2, 45.0f);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, floor_color);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shine);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
  glListBase(lists);
  glCallLists(1, GL_UNSIGNED_BYTE, order);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, card_front);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, card_back);
  glPushMatrix();
  glRotatef(150.0f, 0.0f, 1.0f, 0.0f); /* its back towards the viewer, partly */
  glCallLists(1, GL_UNSIGNED_BYTE, order + 1);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 40.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  static const GLfloat dark[] = {0.05f, 0.05f, 0.05f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("spots");
  glEnable(GL_LIGHTING);
  glEnable(GL_DEPTH_TEST);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dark);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glClearColor(0.02f, 0.02f, 0.05f, 1.0f);
  make_lists();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

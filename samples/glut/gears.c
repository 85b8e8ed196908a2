/* Three toothed gears, each built once into a display list with its own material and drawn
 * through glCallList under its own rotation, as the classic GLUT gears demo draws them: GL_FLAT
 * faces and a smooth bore, a directional (w = 0) light, GL_NORMALIZE for the lists' scaled
 * normals, a list that calls the others, a clear colour, and an idle callback that turns them.
 * An ordinary GLUT program: built against freeglut and against ffl from this one source. */
#include <math.h>
#include <stdlib.h>

#include <GL/glut.h>

static GLuint gears, scene;
static float angle = 0.0f;

/* A gear of `teeth` teeth between radii inner and outer (teeth reach outer + depth), `width`
 * thick, centred on z = 0: front and back faces, the teeth's outward faces and the bore. */
static void gear(float inner, float outer, float width, int teeth, float depth) {
  const float r0 = inner, r1 = outer - depth / 2.0f, r2 = outer + depth / 2.0f;
  const float da = 2.0f * 3.14159265f / (float)teeth / 4.0f;
  int i;

  glShadeModel(GL_FLAT); /* faceted faces and teeth; compiled into the list like any call */
  glNormal3f(0.0f, 0.0f, 1.0f); /* front face */
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= teeth; ++i) {
    const float a = (float)i * 2.0f * 3.14159265f / (float)teeth;
    glVertex3f(r0 * cosf(a), r0 * sinf(a), width * 0.5f);
    glVertex3f(r1 * cosf(a), r1 * sinf(a), width * 0.5f);
    if (i < teeth) {
      glVertex3f(r0 * cosf(a), r0 * sinf(a), width * 0.5f);
      glVertex3f(r1 * cosf(a + 3 * da), r1 * sinf(a + 3 * da), width * 0.5f);
    }
  }
  glEnd();

  glBegin(GL_QUADS); /* front sides of the teeth */
  for (i = 0; i < teeth; ++i) {
    const float a = (float)i * 2.0f * 3.14159265f / (float)teeth;
    glVertex3f(r1 * cosf(a), r1 * sinf(a), width * 0.5f);
    glVertex3f(r2 * cosf(a + da), r2 * sinf(a + da), width * 0.5f);
    glVertex3f(r2 * cosf(a + 2 * da), r2 * sinf(a + 2 * da), width * 0.5f);
    glVertex3f(r1 * cosf(a + 3 * da), r1 * sinf(a + 3 * da), width * 0.5f);
  }
  glEnd();

  glNormal3f(0.0f, 0.0f, -1.0f); /* back face */
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= teeth; ++i) {
    const float a = (float)i * 2.0f * 3.14159265f / (float)teeth;
    glVertex3f(r1 * cosf(a), r1 * sinf(a), -width * 0.5f);
    glVertex3f(r0 * cosf(a), r0 * sinf(a), -width * 0.5f);
    if (i < teeth) {
      glVertex3f(r1 * cosf(a + 3 * da), r1 * sinf(a + 3 * da), -width * 0.5f);
      glVertex3f(r0 * cosf(a), r0 * sinf(a), -width * 0.5f);
    }
  }
  glEnd();

  glBegin(GL_QUAD_STRIP); /* outward faces of the teeth, each with its own normal */
  for (i = 0; i < teeth; ++i) {
    const float a = (float)i * 2.0f * 3.14159265f / (float)teeth;
    float u = r2 * cosf(a + da) - r1 * cosf(a), v = r2 * sinf(a + da) - r1 * sinf(a);
    const float len = sqrtf(u * u + v * v);
    u /= len;
    v /= len;
    glNormal3f(v, -u, 0.0f);
    glVertex3f(r1 * cosf(a), r1 * sinf(a), width * 0.5f);
    glVertex3f(r1 * cosf(a), r1 * sinf(a), -width * 0.5f);
    glNormal3f(cosf(a), sinf(a), 0.0f);
    glVertex3f(r2 * cosf(a + da), r2 * sinf(a + da), width * 0.5f);
    glVertex3f(r2 * cosf(a + da), r2 * sinf(a + da), -width * 0.5f);
    u = r1 * cosf(a + 3 * da) - r2 * cosf(a + 2 * da);
    v = r1 * sinf(a + 3 * da) - r2 * sinf(a + 2 * da);
    glNormal3f(v, -u, 0.0f);
    glVertex3f(r2 * cosf(a + 2 * da), r2 * sinf(a + 2 * da), width * 0.5f);
    glVertex3f(r2 * cosf(a + 2 * da), r2 * sinf(a + 2 * da), -width * 0.5f);
    glNormal3f(cosf(a), sinf(a), 0.0f);
    glVertex3f(r1 * cosf(a + 3 * da), r1 * sinf(a + 3 * da), width * 0.5f);
    glVertex3f(r1 * cosf(a + 3 * da), r1 * sinf(a + 3 * da), -width * 0.5f);
  }
  glVertex3f(r1, 0.0f, width * 0.5f);
  glVertex3f(r1, 0.0f, -width * 0.5f);
  glEnd();

  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUAD_STRIP); /* the bore, smooth */
  for (i = 0; i <= teeth; ++i) {
    const float a = (float)i * 2.0f * 3.14159265f / (float)teeth;
    glNormal3f(-cosf(a), -sinf(a), 0.0f);
    glVertex3f(r0 * cosf(a), r0 * sinf(a), -width * 0.5f);
    glVertex3f(r0 * cosf(a), r0 * sinf(a), width * 0.5f);
  }
  glEnd();
}

static void init(void) {
  static const GLfloat light_position[] = {5.0f, 5.0f, 10.0f, 0.0f};
  static const GLfloat red[] = {0.8f, 0.1f, 0.0f, 1.0f};
  static const GLfloat green[] = {0.0f, 0.8f, 0.2f, 1.0f};
  static const GLfloat blue[] = {0.2f, 0.2f, 1.0f, 1.0f};
  static const GLfloat shine[] = {0.6f, 0.6f, 0.6f, 1.0f};

  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);

  gears = glGenLists(3);
  glNewList(gears, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glMaterialfv(GL_FRONT, GL_SPECULAR, shine);
  glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  gear(1.0f, 4.0f, 1.0f, 20, 0.7f);
  glEndList();
  glNewList(gears + 1, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
  glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
  glPushMatrix();
  glScalef(0.5f, 0.5f, 2.0f); /* the scaled normals that GL_NORMALIZE repairs */
  gear(1.0f, 4.0f, 1.0f, 10, 1.4f);
  glPopMatrix();
  glEndList();
  glNewList(gears + 2, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
  gear(1.3f, 2.0f, 0.5f, 10, 0.7f);
  glEndList();

  scene = glGenLists(1);
  glNewList(scene, GL_COMPILE);
  glPushMatrix();
  glTranslatef(-3.0f, -2.0f, 0.0f);
  glCallList(gears);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(3.1f, -2.0f, 0.0f);
  glCallList(gears + 1);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-3.1f, 4.2f, 0.0f);
  glCallList(gears + 2);
  glPopMatrix();
  glEndList();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f + angle, 0.0f, 1.0f, 0.0f);
  glCallList(scene);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  const GLdouble aspect = (GLdouble)height / (GLdouble)width;
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -aspect, aspect, 5.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -40.0f);
}

static void idle(void) {
  angle += 2.0f;
  glutPostRedisplay();
}

static void key(unsigned char k, int x, int y) {
  (void)x;
  (void)y;
  if (k == 27) exit(0);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(300, 300);
  glutCreateWindow("gears");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutKeyboardFunc(key);
  glutMainLoop();
  return 0;
}

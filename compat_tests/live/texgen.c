/* Texture coordinate generation under the live libGL, whose vertex stage replaces GL's and so
 * must generate them itself: a lit, scaled teapot sphere-mapped (GL_NORMALIZE on), a lit torus
 * with an object-linear s and an eye-linear t set up inside its display list, and a lit sphere
 * whose s comes from the reflection map and t from the normal map. Texture unit 0, GL_MODULATE,
 * over a smooth periodic texture filtered linearly, so that coordinates a rounding apart stay a
 * level apart.
 * Built against freeglut and run by check_live.sh plain and with libffl_gl preloaded. */
#include <GL/freeglut.h>
#include <math.h>

static GLuint texture, torus;

static void init(void) {
  static unsigned char texels[64 * 64 * 3];
  const float tau = 6.28318531f;
  const GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f}, white[] = {1, 1, 1, 1};
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      unsigned char* t = texels + 3 * (64 * j + i);
      t[0] = (unsigned char)(150.0f + 100.0f * sinf(tau * (float)i / 64.0f));
      t[1] = (unsigned char)(150.0f + 100.0f * cosf(tau * (float)j / 64.0f));
      t[2] = (unsigned char)(130.0f + 90.0f * sinf(tau * (float)(i + j) / 64.0f));
    }
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  /* The torus's generation is the list's: planes, modes and enables, run when it is called. */
  torus = glGenLists(1);
  glNewList(torus, GL_COMPILE);
  {
    const GLfloat object_s[] = {0.6f, 0.0f, 0.3f, 0.1f}, eye_t[] = {0.0f, 0.5f, 0.2f, 0.25f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, object_s);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_T, GL_EYE_PLANE, eye_t); /* taken through the modelview of when the list runs */
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glutSolidTorus(0.25, 0.6, 24, 32);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
  }
  glEndList();

  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_LIGHTING);

  /* The teapot, sphere-mapped; scaled, so its normals are only unit under GL_NORMALIZE. */
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_NORMALIZE);
  glPushMatrix();
  glTranslatef(-1.1f, 0.5f, 0.0f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glScalef(1.4f, 1.4f, 1.4f);
  glFrontFace(GL_CW); /* freeglut's teapot winds clockwise */
  glutSolidTeapot(0.6);
  glFrontFace(GL_CCW);
  glPopMatrix();
  glDisable(GL_NORMALIZE);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);

  glPushMatrix();
  glTranslatef(1.2f, 0.6f, 0.0f);
  glRotatef(50.0f, 1.0f, 0.3f, 0.0f);
  glCallList(torus);
  glPopMatrix();

  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glPushMatrix();
  glTranslatef(0.0f, -1.1f, 0.0f);
  glutSolidSphere(0.7, 32, 16);
  glPopMatrix();
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_LIGHTING);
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
  glutCreateWindow("texgen");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

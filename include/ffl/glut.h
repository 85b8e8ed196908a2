/* A window-less GLUT of ffl's own: include this instead of <GL/glut.h> (or put ffl's
 * include/ffl/compat directory first on the include path, so that <GL/gl.h>, <GL/glu.h> and
 * <GL/glut.h> resolve here) and a GLUT program runs unchanged, lit by ffl and drawn to PNG
 * files instead of a window. Library ffl_draw.
 *
 * glutMainLoop calls the reshape callback (or glViewport) with the window size, then draws
 * FFL_GLUT_FRAMES frames (1 if unset): each is what the display callback drew up to its
 * glutSwapBuffers (or its return, single-buffered), drawn by ffl at the window's size and
 * written to FFL_GLUT_OUT (default: the program's name + ".png"; with several frames,
 * "NAME-K.png", K from 0). FFL_GLUT_PATH picks the drawing: glsl-vertex (default), glsl-fragment
 * or cpu. Between frames the idle callback runs and due timers fire, on a clock that advances
 * 1/60 s per frame (glutGet(GLUT_ELAPSED_TIME) reads it), so runs repeat exactly. Input
 * callbacks are kept and never called. Then the accepted GL calls that ffl does not model are
 * named on stderr, and the program exits with status 0 (2 if a frame could not be drawn). */
#ifndef FFL_GLUT_H
#define FFL_GLUT_H

#include "ffl/gl_names.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Values as freeglut 3 defines them. */
#define GLUT_RGB 0
#define GLUT_RGBA 0
#define GLUT_INDEX 1
#define GLUT_SINGLE 0
#define GLUT_DOUBLE 2
#define GLUT_ACCUM 4
#define GLUT_ALPHA 8
#define GLUT_DEPTH 16
#define GLUT_STENCIL 32
#define GLUT_MULTISAMPLE 128
#define GLUT_LEFT_BUTTON 0
#define GLUT_MIDDLE_BUTTON 1
#define GLUT_RIGHT_BUTTON 2
#define GLUT_DOWN 0
#define GLUT_UP 1
#define GLUT_NOT_VISIBLE 0
#define GLUT_VISIBLE 1
#define GLUT_KEY_F1 1
#define GLUT_KEY_LEFT 100
#define GLUT_KEY_UP 101
#define GLUT_KEY_RIGHT 102
#define GLUT_KEY_DOWN 103
#define GLUT_KEY_PAGE_UP 104
#define GLUT_KEY_PAGE_DOWN 105
#define GLUT_KEY_HOME 106
#define GLUT_KEY_END 107
#define GLUT_KEY_INSERT 108
#define GLUT_WINDOW_X 100
#define GLUT_WINDOW_Y 101
#define GLUT_WINDOW_WIDTH 102
#define GLUT_WINDOW_HEIGHT 103
#define GLUT_SCREEN_WIDTH 200
#define GLUT_SCREEN_HEIGHT 201
#define GLUT_INIT_WINDOW_X 500
#define GLUT_INIT_WINDOW_Y 501
#define GLUT_INIT_WINDOW_WIDTH 502
#define GLUT_INIT_WINDOW_HEIGHT 503
#define GLUT_INIT_DISPLAY_MODE 504
#define GLUT_ELAPSED_TIME 700

void fflglutInit(int* argc, char** argv);
void fflglutInitDisplayMode(unsigned int mode);
void fflglutInitWindowSize(int width, int height);
void fflglutInitWindowPosition(int x, int y);
int fflglutCreateWindow(const char* title);
void fflglutDestroyWindow(int window);
int fflglutGetWindow(void);
void fflglutSetWindowTitle(const char* title);
void fflglutReshapeWindow(int width, int height);
void fflglutPositionWindow(int x, int y);
void fflglutFullScreen(void);
void fflglutDisplayFunc(void (*func)(void));
void fflglutReshapeFunc(void (*func)(int width, int height));
void fflglutKeyboardFunc(void (*func)(unsigned char key, int x, int y));
void fflglutSpecialFunc(void (*func)(int key, int x, int y));
void fflglutMouseFunc(void (*func)(int button, int state, int x, int y));
void fflglutMotionFunc(void (*func)(int x, int y));
void fflglutPassiveMotionFunc(void (*func)(int x, int y));
void fflglutVisibilityFunc(void (*func)(int state));
void fflglutIdleFunc(void (*func)(void));
void fflglutTimerFunc(unsigned int milliseconds, void (*func)(int value), int value);
void fflglutPostRedisplay(void);
void fflglutSwapBuffers(void);
int fflglutGet(GLenum what);
void fflglutMainLoop(void);

#define glutInit fflglutInit
#define glutInitDisplayMode fflglutInitDisplayMode
#define glutInitWindowSize fflglutInitWindowSize
#define glutInitWindowPosition fflglutInitWindowPosition
#define glutCreateWindow fflglutCreateWindow
#define glutDestroyWindow fflglutDestroyWindow
#define glutGetWindow fflglutGetWindow
#define glutSetWindowTitle fflglutSetWindowTitle
#define glutReshapeWindow fflglutReshapeWindow
#define glutPositionWindow fflglutPositionWindow
#define glutFullScreen fflglutFullScreen
#define glutDisplayFunc fflglutDisplayFunc
#define glutReshapeFunc fflglutReshapeFunc
#define glutKeyboardFunc fflglutKeyboardFunc
#define glutSpecialFunc fflglutSpecialFunc
#define glutMouseFunc fflglutMouseFunc
#define glutMotionFunc fflglutMotionFunc
#define glutPassiveMotionFunc fflglutPassiveMotionFunc
#define glutVisibilityFunc fflglutVisibilityFunc
#define glutIdleFunc fflglutIdleFunc
#define glutTimerFunc fflglutTimerFunc
#define glutPostRedisplay fflglutPostRedisplay
#define glutSwapBuffers fflglutSwapBuffers
#define glutGet fflglutGet
#define glutMainLoop fflglutMainLoop

#ifdef __cplusplus
}
#endif

#endif /* FFL_GLUT_H */

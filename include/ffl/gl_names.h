/* Maps GL's names onto ffl's drop-in API: include this instead of <GL/gl.h> (and <GL/glu.h>,
 * <GL/glut.h> for the helpers below) and a legacy lighting source compiles unchanged against
 * ffl. Only the calls ffl models are mapped; anything else stays undeclared, so the compiler
 * names what a port still has to replace. */
#ifndef FFL_GL_NAMES_H
#define FFL_GL_NAMES_H

#include "ffl/gl.h"

#define glEnable fflEnable
#define glDisable fflDisable
#define glIsEnabled fflIsEnabled
#define glLightf fflLightf
#define glLighti fflLighti
#define glLightfv fflLightfv
#define glLightiv fflLightiv
#define glGetLightfv fflGetLightfv
#define glGetLightiv fflGetLightiv
#define glMaterialf fflMaterialf
#define glMateriali fflMateriali
#define glMaterialfv fflMaterialfv
#define glMaterialiv fflMaterialiv
#define glGetMaterialfv fflGetMaterialfv
#define glGetMaterialiv fflGetMaterialiv
#define glLightModelf fflLightModelf
#define glLightModeli fflLightModeli
#define glLightModelfv fflLightModelfv
#define glLightModeliv fflLightModeliv
#define glColorMaterial fflColorMaterial
#define glShadeModel fflShadeModel
#define glFrontFace fflFrontFace
#define glMatrixMode fflMatrixMode
#define glLoadIdentity fflLoadIdentity
#define glLoadMatrixf fflLoadMatrixf
#define glLoadMatrixd fflLoadMatrixd
#define glMultMatrixf fflMultMatrixf
#define glMultMatrixd fflMultMatrixd
#define glLoadTransposeMatrixf fflLoadTransposeMatrixf
#define glLoadTransposeMatrixd fflLoadTransposeMatrixd
#define glMultTransposeMatrixf fflMultTransposeMatrixf
#define glMultTransposeMatrixd fflMultTransposeMatrixd
#define glPushMatrix fflPushMatrix
#define glPopMatrix fflPopMatrix
#define glTranslatef fflTranslatef
#define glTranslated fflTranslated
#define glRotatef fflRotatef
#define glRotated fflRotated
#define glScalef fflScalef
#define glScaled fflScaled
#define glFrustum fflFrustum
#define glOrtho fflOrtho
#define glBegin fflBegin
#define glEnd fflEnd
#define glVertex2f fflVertex2f
#define glVertex2d fflVertex2d
#define glVertex3f fflVertex3f
#define glVertex3d fflVertex3d
#define glVertex4f fflVertex4f
#define glVertex4d fflVertex4d
#define glVertex2fv fflVertex2fv
#define glVertex2dv fflVertex2dv
#define glVertex3fv fflVertex3fv
#define glVertex3dv fflVertex3dv
#define glVertex4fv fflVertex4fv
#define glVertex4dv fflVertex4dv
#define glNormal3b fflNormal3b
#define glNormal3s fflNormal3s
#define glNormal3i fflNormal3i
#define glNormal3f fflNormal3f
#define glNormal3d fflNormal3d
#define glNormal3bv fflNormal3bv
#define glNormal3sv fflNormal3sv
#define glNormal3iv fflNormal3iv
#define glNormal3fv fflNormal3fv
#define glNormal3dv fflNormal3dv
#define glColor3f fflColor3f
#define glColor3d fflColor3d
#define glColor3ub fflColor3ub
#define glColor4f fflColor4f
#define glColor4d fflColor4d
#define glColor4ub fflColor4ub
#define glColor3fv fflColor3fv
#define glColor3dv fflColor3dv
#define glColor3ubv fflColor3ubv
#define glColor4fv fflColor4fv
#define glColor4dv fflColor4dv
#define glColor4ubv fflColor4ubv
#define glPushAttrib fflPushAttrib
#define glPopAttrib fflPopAttrib
#define glViewport fflViewport
#define glClearColor fflClearColor
#define glClear fflClear
#define glGetError fflGetError
#define glGetFloatv fflGetFloatv
#define glGetIntegerv fflGetIntegerv
#define glGenLists fflGenLists
#define glNewList fflNewList
#define glEndList fflEndList
#define glCallList fflCallList
#define glCallLists fflCallLists
#define glListBase fflListBase
#define glDeleteLists fflDeleteLists
#define glIsList fflIsList
#define gluPerspective fflgluPerspective
#define gluLookAt fflgluLookAt
#define glutSolidSphere fflglutSolidSphere
#define glutSolidCube fflglutSolidCube
#define glutSolidTorus fflglutSolidTorus
#define glutSolidCone fflglutSolidCone
#define glutSolidTeapot fflglutSolidTeapot

#endif /* FFL_GL_NAMES_H */

/* ffl's drop-in C API: GL 1.x's lighting, matrix and immediate-mode calls with GL's signatures,
 * as fflLightfv, fflMaterialfv, ... on an ffl context instead of a GL driver. Include
 * "ffl/gl_names.h" instead of <GL/gl.h> to compile legacy code against it unchanged; draw what
 * it captured with "ffl/gl_draw.h", or light it on the CPU with fflLightCaptured.
 *
 * Errors follow GL: a rejected call changes nothing and records an error for fflGetError. A
 * null pointer where GL reads an array records GL_INVALID_VALUE. With no current context every
 * call does nothing and queries return 0. Contexts are per thread (fflMakeCurrent). */
#ifndef FFL_GL_H
#define FFL_GL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* GL's types, as <GL/gl.h> declares them (identical typedefs may be repeated). */
typedef unsigned int GLenum;
typedef unsigned char GLboolean;
typedef unsigned int GLbitfield;
typedef void GLvoid;
typedef signed char GLbyte;
typedef short GLshort;
typedef int GLint;
typedef int GLsizei;
typedef unsigned char GLubyte;
typedef unsigned short GLushort;
typedef unsigned int GLuint;
typedef float GLfloat;
typedef float GLclampf;
typedef double GLdouble;
typedef double GLclampd;

/* GL's enum values (through GL 1.3), unless <GL/gl.h> came first. */
#ifndef GL_VERSION_1_1
#include "ffl/gl_enum_values.h"
#endif

typedef struct FflContext FflContext;

/* A context with `max_lights` lights (GL_MAX_LIGHTS; 8 when 0 or less), not yet current. */
FflContext* fflCreateContext(int max_lights);
void fflDestroyContext(FflContext* context); /* also releases it if current */
void fflMakeCurrent(FflContext* context);     /* NULL: none */
FflContext* fflGetCurrentContext(void);

/* Captured immediate-mode geometry: every glVertex with the state it was lit with. */
size_t fflCapturedVertexCount(void);
void fflClearCapture(void);
/* Lights every captured vertex on the CPU (ffl's float reference, GL 2.1 section 2.14.1) into
 * `count` RGBA quadruples per output; any output may be NULL. Returns the vertices written. */
size_t fflLightCaptured(GLfloat* front_rgba, GLfloat* back_rgba, GLfloat* front_secondary_rgba,
                        GLfloat* back_secondary_rgba, size_t count);

void fflEnable(GLenum cap);
void fflDisable(GLenum cap);
GLboolean fflIsEnabled(GLenum cap);

void fflLightf(GLenum light, GLenum pname, GLfloat param);
void fflLighti(GLenum light, GLenum pname, GLint param);
void fflLightfv(GLenum light, GLenum pname, const GLfloat* params);
void fflLightiv(GLenum light, GLenum pname, const GLint* params);
void fflGetLightfv(GLenum light, GLenum pname, GLfloat* params);
void fflGetLightiv(GLenum light, GLenum pname, GLint* params);
void fflMaterialf(GLenum face, GLenum pname, GLfloat param);
void fflMateriali(GLenum face, GLenum pname, GLint param);
void fflMaterialfv(GLenum face, GLenum pname, const GLfloat* params);
void fflMaterialiv(GLenum face, GLenum pname, const GLint* params);
void fflGetMaterialfv(GLenum face, GLenum pname, GLfloat* params);
void fflGetMaterialiv(GLenum face, GLenum pname, GLint* params);
void fflLightModelf(GLenum pname, GLfloat param);
void fflLightModeli(GLenum pname, GLint param);
void fflLightModelfv(GLenum pname, const GLfloat* params);
void fflLightModeliv(GLenum pname, const GLint* params);
void fflColorMaterial(GLenum face, GLenum mode);
void fflShadeModel(GLenum mode);
void fflFrontFace(GLenum mode);

void fflMatrixMode(GLenum mode);
void fflLoadIdentity(void);
void fflLoadMatrixf(const GLfloat* m);
void fflLoadMatrixd(const GLdouble* m);
void fflMultMatrixf(const GLfloat* m);
void fflMultMatrixd(const GLdouble* m);
void fflLoadTransposeMatrixf(const GLfloat* m);
void fflLoadTransposeMatrixd(const GLdouble* m);
void fflMultTransposeMatrixf(const GLfloat* m);
void fflMultTransposeMatrixd(const GLdouble* m);
void fflPushMatrix(void);
void fflPopMatrix(void);
void fflTranslatef(GLfloat x, GLfloat y, GLfloat z);
void fflTranslated(GLdouble x, GLdouble y, GLdouble z);
void fflRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z);
void fflRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z);
void fflScalef(GLfloat x, GLfloat y, GLfloat z);
void fflScaled(GLdouble x, GLdouble y, GLdouble z);
void fflFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble z_near, GLdouble z_far);
void fflOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble z_near, GLdouble z_far);

void fflBegin(GLenum mode);
void fflEnd(void);
void fflVertex2f(GLfloat x, GLfloat y);
void fflVertex2d(GLdouble x, GLdouble y);
void fflVertex3f(GLfloat x, GLfloat y, GLfloat z);
void fflVertex3d(GLdouble x, GLdouble y, GLdouble z);
void fflVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
void fflVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w);
void fflVertex2fv(const GLfloat* v);
void fflVertex2dv(const GLdouble* v);
void fflVertex3fv(const GLfloat* v);
void fflVertex3dv(const GLdouble* v);
void fflVertex4fv(const GLfloat* v);
void fflVertex4dv(const GLdouble* v);
void fflNormal3b(GLbyte x, GLbyte y, GLbyte z);
void fflNormal3s(GLshort x, GLshort y, GLshort z);
void fflNormal3i(GLint x, GLint y, GLint z);
void fflNormal3f(GLfloat x, GLfloat y, GLfloat z);
void fflNormal3d(GLdouble x, GLdouble y, GLdouble z);
void fflNormal3bv(const GLbyte* v);
void fflNormal3sv(const GLshort* v);
void fflNormal3iv(const GLint* v);
void fflNormal3fv(const GLfloat* v);
void fflNormal3dv(const GLdouble* v);
void fflColor3f(GLfloat r, GLfloat g, GLfloat b);
void fflColor3d(GLdouble r, GLdouble g, GLdouble b);
void fflColor3ub(GLubyte r, GLubyte g, GLubyte b);
void fflColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
void fflColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a);
void fflColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a);
void fflColor3fv(const GLfloat* v);
void fflColor3dv(const GLdouble* v);
void fflColor3ubv(const GLubyte* v);
void fflColor4fv(const GLfloat* v);
void fflColor4dv(const GLdouble* v);
void fflColor4ubv(const GLubyte* v);

/* Client vertex arrays (GL 2.1 section 2.8): vertex, normal and colour arrays of every type GL
 * takes, read when drawn (integer normals and colours normalised as GL does); a draw inside a
 * display list is compiled with its data. The other arrays are accepted and not read.
 * fflIsEnabled answers for GL_VERTEX_ARRAY, GL_NORMAL_ARRAY and GL_COLOR_ARRAY. */
void fflEnableClientState(GLenum array);
void fflDisableClientState(GLenum array);
void fflVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer);
void fflNormalPointer(GLenum type, GLsizei stride, const GLvoid* pointer);
void fflColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer);
void fflTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer);
void fflInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer);
void fflArrayElement(GLint i);
void fflDrawArrays(GLenum mode, GLint first, GLsizei count);
void fflDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices);
void fflDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const GLvoid* indices);
void fflMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount);
void fflPushClientAttrib(GLbitfield mask);
void fflPopClientAttrib(void);

/* The attribute stack (16 deep): the groups ffl holds are listed in ffl/context.h. */
void fflPushAttrib(GLbitfield mask);
void fflPopAttrib(void);

void fflViewport(GLint x, GLint y, GLsizei width, GLsizei height);
void fflClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
void fflClear(GLbitfield mask);
GLenum fflGetError(void);
void fflGetFloatv(GLenum pname, GLfloat* params);
void fflGetIntegerv(GLenum pname, GLint* params);

/* Display lists (GL 2.1 section 5.4). Every call above except the queries, fflGetError and
 * the list management calls themselves can be compiled into a list; glCallList replays it
 * under the state current then. Lists may call lists, 64 deep (GL_MAX_LIST_NESTING). */
GLuint fflGenLists(GLsizei range);
void fflNewList(GLuint list, GLenum mode);
void fflEndList(void);
void fflCallList(GLuint list);
void fflCallLists(GLsizei n, GLenum type, const GLvoid* lists);
void fflListBase(GLuint base);
void fflDeleteLists(GLuint list, GLsizei range);
GLboolean fflIsList(GLuint list);

/* glGetString: GL_VENDOR "ffl", GL_RENDERER, GL_VERSION "2.1 ffl X.Y.Z", GL_EXTENSIONS "". */
const GLubyte* fflGetString(GLenum name);
/* GL_COLOR_CLEAR_VALUE and the other queries above also answer through fflGetFloatv. */

/* Rasterisation and per-fragment state, recorded with each primitive and honoured by every
 * drawing path (ffl/gl_draw.h): the depth test (glEnable(GL_DEPTH_TEST)), function and mask,
 * culling (GL_CULL_FACE), polygon modes, the viewport, the scissor test (GL_SCISSOR_TEST) and
 * box, polygon offset (GL_POLYGON_OFFSET_FILL, _LINE, _POINT), and point and line sizes.
 * Queried with fflGetFloatv/fflGetIntegerv and fflIsEnabled. */
void fflDepthFunc(GLenum func);
void fflDepthMask(GLboolean flag);
void fflCullFace(GLenum mode);
void fflPolygonMode(GLenum face, GLenum mode);
void fflScissor(GLint x, GLint y, GLsizei width, GLsizei height);
void fflPointSize(GLfloat size);
void fflLineWidth(GLfloat width);
void fflPolygonOffset(GLfloat factor, GLfloat units);

/* Evaluators (GL 2.1 section 5.1): Bezier maps of vertices (GL_MAPn_VERTEX_3/4), normals
 * (GL_MAPn_NORMAL, or GL_AUTO_NORMAL's analytic normals) and colours (GL_MAPn_COLOR_4), their
 * grids, and glEvalCoord/glEvalPoint/glEvalMesh drawing them as vertices ffl lights. The
 * texture-coordinate and index maps are accepted and not evaluated. Double forms are converted
 * to float; a stride counts values. */
void fflMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points);
void fflMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble* points);
void fflMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride,
              GLint vorder, const GLfloat* points);
void fflMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2,
              GLint vstride, GLint vorder, const GLdouble* points);
void fflMapGrid1f(GLint n, GLfloat u1, GLfloat u2);
void fflMapGrid1d(GLint n, GLdouble u1, GLdouble u2);
void fflMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2);
void fflMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2);
void fflEvalCoord1f(GLfloat u);
void fflEvalCoord1d(GLdouble u);
void fflEvalCoord1fv(const GLfloat* u);
void fflEvalCoord1dv(const GLdouble* u);
void fflEvalCoord2f(GLfloat u, GLfloat v);
void fflEvalCoord2d(GLdouble u, GLdouble v);
void fflEvalCoord2fv(const GLfloat* uv);
void fflEvalCoord2dv(const GLdouble* uv);
void fflEvalPoint1(GLint i);
void fflEvalPoint2(GLint i, GLint j);
void fflEvalMesh1(GLenum mode, GLint i1, GLint i2);
void fflEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);

/* Accepted and not modelled: GL 1.x calls that change neither lighting nor the geometry ffl
 * captures (depth range, stencil, blending, fog, textures, pixels, selection), so that old
 * programs compile and run. Each does nothing; fflAcceptedCalls() names those that were called
 * (ffl/glut.h prints them when a program ends). fflGenTextures hands out names, fflRenderMode
 * returns 0. */
void fflDepthRange(GLclampd z_near, GLclampd z_far);
void fflClearDepth(GLclampd depth);
void fflLineStipple(GLint factor, GLushort pattern);
void fflPolygonStipple(const GLubyte* mask);
void fflHint(GLenum target, GLenum mode);
void fflFlush(void);
void fflFinish(void);
void fflBlendFunc(GLenum sfactor, GLenum dfactor);
void fflAlphaFunc(GLenum func, GLclampf ref);
void fflColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a);
void fflLogicOp(GLenum opcode);
void fflStencilFunc(GLenum func, GLint ref, GLuint mask);
void fflStencilOp(GLenum fail, GLenum zfail, GLenum zpass);
void fflStencilMask(GLuint mask);
void fflClearStencil(GLint s);
void fflClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
void fflAccum(GLenum op, GLfloat value);
void fflDrawBuffer(GLenum mode);
void fflReadBuffer(GLenum mode);
void fflPixelStorei(GLenum pname, GLint param);
void fflPixelZoom(GLfloat x, GLfloat y);
void fflFogf(GLenum pname, GLfloat param);
void fflFogi(GLenum pname, GLint param);
void fflFogfv(GLenum pname, const GLfloat* params);
void fflFogiv(GLenum pname, const GLint* params);
void fflClipPlane(GLenum plane, const GLdouble* equation);
void fflTexParameteri(GLenum target, GLenum pname, GLint param);
void fflTexParameterf(GLenum target, GLenum pname, GLfloat param);
void fflTexParameterfv(GLenum target, GLenum pname, const GLfloat* params);
void fflTexEnvi(GLenum target, GLenum pname, GLint param);
void fflTexEnvf(GLenum target, GLenum pname, GLfloat param);
void fflTexEnvfv(GLenum target, GLenum pname, const GLfloat* params);
void fflTexGeni(GLenum coord, GLenum pname, GLint param);
void fflTexGenf(GLenum coord, GLenum pname, GLfloat param);
void fflTexGenfv(GLenum coord, GLenum pname, const GLfloat* params);
void fflTexImage1D(GLenum target, GLint level, GLint internal_format, GLsizei width, GLint border, GLenum format, GLenum type, const GLvoid* pixels);
void fflTexImage2D(GLenum target, GLint level, GLint internal_format, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, const GLvoid* pixels);
void fflTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels);
void fflBindTexture(GLenum target, GLuint texture);
void fflDeleteTextures(GLsizei n, const GLuint* textures);
void fflTexCoord1f(GLfloat s);
void fflTexCoord2f(GLfloat s, GLfloat t);
void fflTexCoord2d(GLdouble s, GLdouble t);
void fflTexCoord2fv(const GLfloat* v);
void fflTexCoord3f(GLfloat s, GLfloat t, GLfloat r);
void fflTexCoord2i(GLint s, GLint t);
void fflTexCoord2s(GLshort s, GLshort t);
void fflTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q);
void fflTexCoord2dv(const GLdouble* v);
void fflTexCoord3fv(const GLfloat* v);
void fflTexCoord4fv(const GLfloat* v);
/* The other component types: vertices and texture coordinates convert directly, integer
 * colours as GL 2.1 table 2.9 says; glRect draws GL 2.1 section 2.10's polygon. */
void fflVertex2s(GLshort x, GLshort y);
void fflVertex2sv(const GLshort* v);
void fflVertex2i(GLint x, GLint y);
void fflVertex2iv(const GLint* v);
void fflVertex3s(GLshort x, GLshort y, GLshort z);
void fflVertex3sv(const GLshort* v);
void fflVertex3i(GLint x, GLint y, GLint z);
void fflVertex3iv(const GLint* v);
void fflVertex4s(GLshort x, GLshort y, GLshort z, GLshort w);
void fflVertex4sv(const GLshort* v);
void fflVertex4i(GLint x, GLint y, GLint z, GLint w);
void fflVertex4iv(const GLint* v);
void fflColor3b(GLbyte r, GLbyte g, GLbyte b);
void fflColor3bv(const GLbyte* v);
void fflColor3s(GLshort r, GLshort g, GLshort b);
void fflColor3sv(const GLshort* v);
void fflColor3i(GLint r, GLint g, GLint b);
void fflColor3iv(const GLint* v);
void fflColor3us(GLushort r, GLushort g, GLushort b);
void fflColor3usv(const GLushort* v);
void fflColor3ui(GLuint r, GLuint g, GLuint b);
void fflColor3uiv(const GLuint* v);
void fflColor4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a);
void fflColor4bv(const GLbyte* v);
void fflColor4s(GLshort r, GLshort g, GLshort b, GLshort a);
void fflColor4sv(const GLshort* v);
void fflColor4i(GLint r, GLint g, GLint b, GLint a);
void fflColor4iv(const GLint* v);
void fflColor4us(GLushort r, GLushort g, GLushort b, GLushort a);
void fflColor4usv(const GLushort* v);
void fflColor4ui(GLuint r, GLuint g, GLuint b, GLuint a);
void fflColor4uiv(const GLuint* v);
void fflTexCoord1s(GLshort s);
void fflTexCoord1sv(const GLshort* v);
void fflTexCoord1i(GLint s);
void fflTexCoord1iv(const GLint* v);
void fflTexCoord1fv(const GLfloat* v);
void fflTexCoord1d(GLdouble s);
void fflTexCoord1dv(const GLdouble* v);
void fflTexCoord2sv(const GLshort* v);
void fflTexCoord2iv(const GLint* v);
void fflTexCoord3s(GLshort s, GLshort t, GLshort r);
void fflTexCoord3sv(const GLshort* v);
void fflTexCoord3i(GLint s, GLint t, GLint r);
void fflTexCoord3iv(const GLint* v);
void fflTexCoord3d(GLdouble s, GLdouble t, GLdouble r);
void fflTexCoord3dv(const GLdouble* v);
void fflTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q);
void fflTexCoord4sv(const GLshort* v);
void fflTexCoord4i(GLint s, GLint t, GLint r, GLint q);
void fflTexCoord4iv(const GLint* v);
void fflTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q);
void fflTexCoord4dv(const GLdouble* v);
void fflRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2);
void fflRectsv(const GLshort* v1, const GLshort* v2);
void fflRecti(GLint x1, GLint y1, GLint x2, GLint y2);
void fflRectiv(const GLint* v1, const GLint* v2);
void fflRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2);
void fflRectfv(const GLfloat* v1, const GLfloat* v2);
void fflRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2);
void fflRectdv(const GLdouble* v1, const GLdouble* v2);
void fflEdgeFlag(GLboolean flag);
void fflRasterPos2f(GLfloat x, GLfloat y);
void fflRasterPos2i(GLint x, GLint y);
void fflRasterPos3f(GLfloat x, GLfloat y, GLfloat z);
void fflBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, const GLubyte* bitmap);
void fflDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels);
void fflInitNames(void);
void fflLoadName(GLuint name);
void fflPushName(GLuint name);
void fflPopName(void);
void fflSelectBuffer(GLsizei size, GLuint* buffer);
void fflGenTextures(GLsizei n, GLuint* textures);
GLboolean fflIsTexture(GLuint texture);
GLint fflRenderMode(GLenum mode);
/* The accepted calls made on the current context so far, by GL name, space-separated ("" if
 * none, or without a context). */
const char* fflAcceptedCalls(void);

/* GLU's quadrics, vertex for vertex as Debian's libGLU draws them (see ffl/glu.h). Texture
 * coordinates are not modelled: gluQuadricTexture is accepted. An error (too few slices, a
 * negative radius, an unknown enum) goes to the quadric's GLU_ERROR callback, as in GLU. */
#ifndef GLU_SMOOTH
#define GLU_SMOOTH 100000
#define GLU_FLAT 100001
#define GLU_NONE 100002
#define GLU_POINT 100010
#define GLU_LINE 100011
#define GLU_FILL 100012
#define GLU_SILHOUETTE 100013
#define GLU_OUTSIDE 100020
#define GLU_INSIDE 100021
#define GLU_ERROR 100103
#define GLU_INVALID_ENUM 100900
#define GLU_INVALID_VALUE 100901
#define GLU_OUT_OF_MEMORY 100902
#endif
typedef struct GLUquadric GLUquadric;
typedef GLUquadric GLUquadricObj;
typedef void (*FflGluCallback)(void); /* GLU's _GLUfuncptr; a GLU_ERROR callback takes a GLenum */
GLUquadric* fflgluNewQuadric(void);
void fflgluDeleteQuadric(GLUquadric* quadric);
void fflgluQuadricNormals(GLUquadric* quadric, GLenum normals);
void fflgluQuadricOrientation(GLUquadric* quadric, GLenum orientation);
void fflgluQuadricDrawStyle(GLUquadric* quadric, GLenum draw_style);
void fflgluQuadricTexture(GLUquadric* quadric, GLboolean texture_coords);
void fflgluQuadricCallback(GLUquadric* quadric, GLenum which, FflGluCallback callback);
void fflgluSphere(GLUquadric* quadric, GLdouble radius, GLint slices, GLint stacks);
void fflgluCylinder(GLUquadric* quadric, GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks);
void fflgluDisk(GLUquadric* quadric, GLdouble inner, GLdouble outer, GLint slices, GLint loops);
void fflgluPartialDisk(GLUquadric* quadric, GLdouble inner, GLdouble outer, GLint slices, GLint loops,
                       GLdouble start_degrees, GLdouble sweep_degrees);

/* GLU's matrices and every freeglut 3 shape (solid and wire), issued as the GL calls they make;
 * the shapes are vertex for vertex freeglut's (ffl/glu.h). A sponge deeper than 8 levels is
 * GL_INVALID_VALUE, as are GLUT counts outside [0, 4096]. */
void fflgluPerspective(GLdouble fovy, GLdouble aspect, GLdouble z_near, GLdouble z_far);
void fflgluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top); /* glOrtho, depth [-1, 1] */
void fflgluLookAt(GLdouble eye_x, GLdouble eye_y, GLdouble eye_z, GLdouble center_x, GLdouble center_y,
                  GLdouble center_z, GLdouble up_x, GLdouble up_y, GLdouble up_z);
void fflglutSolidSphere(GLdouble radius, GLint slices, GLint stacks);
void fflglutSolidCube(GLdouble size);
void fflglutSolidTorus(GLdouble inner_radius, GLdouble outer_radius, GLint sides, GLint rings);
void fflglutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks);
void fflglutSolidTeapot(GLdouble size);
void fflglutWireSphere(GLdouble radius, GLint slices, GLint stacks);
void fflglutWireCube(GLdouble size);
void fflglutWireTorus(GLdouble inner_radius, GLdouble outer_radius, GLint sides, GLint rings);
void fflglutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks);
void fflglutWireTeapot(GLdouble size);
void fflglutSolidTetrahedron(void);
void fflglutWireTetrahedron(void);
void fflglutSolidOctahedron(void);
void fflglutWireOctahedron(void);
void fflglutSolidDodecahedron(void);
void fflglutWireDodecahedron(void);
void fflglutSolidIcosahedron(void);
void fflglutWireIcosahedron(void);
void fflglutSolidRhombicDodecahedron(void);
void fflglutWireRhombicDodecahedron(void);
void fflglutSolidTeacup(GLdouble size);
void fflglutWireTeacup(GLdouble size);
void fflglutSolidTeaspoon(GLdouble size);
void fflglutWireTeaspoon(GLdouble size);
void fflglutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);
void fflglutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);
void fflglutSolidSierpinskiSponge(int levels, GLdouble offset[3], GLdouble scale);
void fflglutWireSierpinskiSponge(int levels, GLdouble offset[3], GLdouble scale);

#ifdef __cplusplus
}  /* extern "C" */

namespace ffl {
struct Capture;
class Context;
/* The current context's state and capture, for C++ back ends (gl_draw); null without one. */
const Capture* current_capture();
}  // namespace ffl
#endif

#endif /* FFL_GL_H */

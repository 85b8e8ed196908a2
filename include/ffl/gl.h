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

/* GL's enum values for the calls below (GL 2.1's gl.h), unless <GL/gl.h> came first. */
#ifndef GL_VERSION_1_1
#define GL_NO_ERROR 0
#define GL_INVALID_ENUM 0x0500
#define GL_INVALID_VALUE 0x0501
#define GL_INVALID_OPERATION 0x0502
#define GL_STACK_OVERFLOW 0x0503
#define GL_STACK_UNDERFLOW 0x0504
#define GL_OUT_OF_MEMORY 0x0505
#define GL_LIGHTING 0x0B50
#define GL_LIGHT0 0x4000
#define GL_LIGHT1 0x4001
#define GL_LIGHT2 0x4002
#define GL_LIGHT3 0x4003
#define GL_LIGHT4 0x4004
#define GL_LIGHT5 0x4005
#define GL_LIGHT6 0x4006
#define GL_LIGHT7 0x4007
#define GL_NORMALIZE 0x0BA1
#define GL_RESCALE_NORMAL 0x803A
#define GL_COLOR_MATERIAL 0x0B57
#define GL_CULL_FACE 0x0B44
#define GL_DEPTH_TEST 0x0B71
#define GL_AMBIENT 0x1200
#define GL_DIFFUSE 0x1201
#define GL_SPECULAR 0x1202
#define GL_POSITION 0x1203
#define GL_SPOT_DIRECTION 0x1204
#define GL_SPOT_EXPONENT 0x1205
#define GL_SPOT_CUTOFF 0x1206
#define GL_CONSTANT_ATTENUATION 0x1207
#define GL_LINEAR_ATTENUATION 0x1208
#define GL_QUADRATIC_ATTENUATION 0x1209
#define GL_EMISSION 0x1600
#define GL_SHININESS 0x1601
#define GL_AMBIENT_AND_DIFFUSE 0x1602
#define GL_COLOR_INDEXES 0x1603
#define GL_FRONT 0x0404
#define GL_BACK 0x0405
#define GL_FRONT_AND_BACK 0x0408
#define GL_LIGHT_MODEL_LOCAL_VIEWER 0x0B51
#define GL_LIGHT_MODEL_TWO_SIDE 0x0B52
#define GL_LIGHT_MODEL_AMBIENT 0x0B53
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#define GL_SINGLE_COLOR 0x81F9
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#define GL_FLAT 0x1D00
#define GL_SMOOTH 0x1D01
#define GL_CW 0x0900
#define GL_CCW 0x0901
#define GL_MODELVIEW 0x1700
#define GL_PROJECTION 0x1701
#define GL_TEXTURE 0x1702
#define GL_POINTS 0x0000
#define GL_LINES 0x0001
#define GL_LINE_LOOP 0x0002
#define GL_LINE_STRIP 0x0003
#define GL_TRIANGLES 0x0004
#define GL_TRIANGLE_STRIP 0x0005
#define GL_TRIANGLE_FAN 0x0006
#define GL_QUADS 0x0007
#define GL_QUAD_STRIP 0x0008
#define GL_POLYGON 0x0009
#define GL_CURRENT_COLOR 0x0B00
#define GL_CURRENT_NORMAL 0x0B02
#define GL_SHADE_MODEL 0x0B54
#define GL_COLOR_MATERIAL_FACE 0x0B55
#define GL_COLOR_MATERIAL_PARAMETER 0x0B56
#define GL_FRONT_FACE 0x0B46
#define GL_MATRIX_MODE 0x0BA0
#define GL_MODELVIEW_STACK_DEPTH 0x0BA3
#define GL_PROJECTION_STACK_DEPTH 0x0BA4
#define GL_TEXTURE_STACK_DEPTH 0x0BA5
#define GL_MODELVIEW_MATRIX 0x0BA6
#define GL_PROJECTION_MATRIX 0x0BA7
#define GL_TEXTURE_MATRIX 0x0BA8
#define GL_MAX_LIGHTS 0x0D31
#define GL_MAX_MODELVIEW_STACK_DEPTH 0x0D36
#define GL_MAX_PROJECTION_STACK_DEPTH 0x0D38
#define GL_MAX_TEXTURE_STACK_DEPTH 0x0D39
#define GL_VIEWPORT 0x0BA2
#define GL_DEPTH_BUFFER_BIT 0x0100
#define GL_STENCIL_BUFFER_BIT 0x0400
#define GL_COLOR_BUFFER_BIT 0x4000
#define GL_TRUE 1
#define GL_FALSE 0
#define GL_ACCUM_BUFFER_BIT 0x00000200
#define GL_CURRENT_BIT 0x00000001
#define GL_POLYGON_BIT 0x00000008
#define GL_LIGHTING_BIT 0x00000040
#define GL_VIEWPORT_BIT 0x00000800
#define GL_TRANSFORM_BIT 0x00001000
#define GL_ENABLE_BIT 0x00002000
#define GL_ALL_ATTRIB_BITS 0xFFFFFFFF
#define GL_ATTRIB_STACK_DEPTH 0x0BB0
#define GL_MAX_ATTRIB_STACK_DEPTH 0x0D35
#define GL_COMPILE 0x1300
#define GL_COMPILE_AND_EXECUTE 0x1301
#define GL_LIST_MODE 0x0B30
#define GL_MAX_LIST_NESTING 0x0B31
#define GL_LIST_BASE 0x0B32
#define GL_LIST_INDEX 0x0B33
#define GL_BYTE 0x1400
#define GL_UNSIGNED_BYTE 0x1401
#define GL_SHORT 0x1402
#define GL_UNSIGNED_SHORT 0x1403
#define GL_INT 0x1404
#define GL_UNSIGNED_INT 0x1405
#define GL_FLOAT 0x1406
#define GL_2_BYTES 0x1407
#define GL_3_BYTES 0x1408
#define GL_4_BYTES 0x1409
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

/* GLU and GLUT helpers, issued as the GL calls they make. */
void fflgluPerspective(GLdouble fovy, GLdouble aspect, GLdouble z_near, GLdouble z_far);
void fflgluLookAt(GLdouble eye_x, GLdouble eye_y, GLdouble eye_z, GLdouble center_x, GLdouble center_y,
                  GLdouble center_z, GLdouble up_x, GLdouble up_y, GLdouble up_z);
void fflglutSolidSphere(GLdouble radius, GLint slices, GLint stacks);
void fflglutSolidCube(GLdouble size);
void fflglutSolidTorus(GLdouble inner_radius, GLdouble outer_radius, GLint sides, GLint rings);
void fflglutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks);
void fflglutSolidTeapot(GLdouble size);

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

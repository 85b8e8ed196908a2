// Fuzz target: random sequences of the C drop-in API's calls (ffl/gl.h): every argument type
// conversion, null pointers, GLUT helpers with any counts, capture clearing and CPU lighting,
// contexts made current, released and destroyed, display lists, the attribute stacks and vertex
// arrays. Checks GL's rule through the API's own queries: a call that raised an error leaves
// every queryable value as it was (a list or a draw runs many calls, so those are not checked).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "ffl/gl.h"
#include "fuzz_bytes.h"

namespace {

// What the C API lets a caller read back: every light and material parameter, the light
// model, enables, matrices, stack depths, the current normal and colour.
std::vector<float> snapshot() {
  std::vector<float> s;
  GLint max_lights = 0;
  fflGetIntegerv(GL_MAX_LIGHTS, &max_lights);
  float v[16];
  auto take = [&](int n) { s.insert(s.end(), v, v + n); };
  for (GLint i = 0; i < max_lights; ++i) {
    for (GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION}) { fflGetLightfv(GL_LIGHT0 + i, p, v); take(4); }
    fflGetLightfv(GL_LIGHT0 + i, GL_SPOT_DIRECTION, v); take(3);
    for (GLenum p : {GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION}) {
      fflGetLightfv(GL_LIGHT0 + i, p, v);
      take(1);
    }
    s.push_back(fflIsEnabled(GL_LIGHT0 + i));
  }
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    for (GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION}) { fflGetMaterialfv(face, p, v); take(4); }
    fflGetMaterialfv(face, GL_SHININESS, v); take(1);
  }
  for (GLenum p : {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX}) { fflGetFloatv(p, v); take(16); }
  for (GLenum p : {GL_LIGHT_MODEL_AMBIENT, GL_CURRENT_COLOR}) { fflGetFloatv(p, v); take(4); }
  fflGetFloatv(GL_CURRENT_NORMAL, v); take(3);
  for (GLenum p : {GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_MATRIX_MODE, GL_SHADE_MODEL, GL_FRONT_FACE,
                   GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_LOCAL_VIEWER,
                   GL_LIGHT_MODEL_COLOR_CONTROL}) {
    GLint i = 0;
    fflGetIntegerv(p, &i);
    s.push_back(static_cast<float>(i));
  }
  for (GLenum cap : {GL_LIGHTING, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_COLOR_MATERIAL}) s.push_back(fflIsEnabled(cap));
  return s;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ffl::fuzz::Bytes in(data, size);
  FflContext* context = fflCreateContext(in.byte() % 12);
  fflMakeCurrent(context);
  for (int step = 0; step < 200 && !in.empty(); ++step) {
    const std::uint8_t op = in.byte();
    const bool null = in.byte() % 8 == 0;
    float v[16];
    for (float& x : v) x = in.number();
    double dv[16];
    for (int k = 0; k < 16; ++k) dv[k] = v[k];
    GLint iv[4];
    for (GLint& x : iv) x = static_cast<GLint>(in.byte()) * (in.byte() % 2 ? 1 : -1) << (in.byte() % 24);
    const GLbyte bv[3] = {GLbyte(in.byte()), GLbyte(in.byte()), GLbyte(in.byte())};
    const GLshort sv[3] = {GLshort(iv[0]), GLshort(iv[1]), GLshort(iv[2])};
    const GLubyte uv[4] = {in.byte(), in.byte(), in.byte(), in.byte()};
    const GLenum a = in.enumeration(), b = in.enumeration();
    // Tessellation counts: mostly small (some negative), now and then past the 4096 limit.
    const GLint count = in.byte() % 8 == 0 ? 4097 + in.byte() : static_cast<GLint>(in.byte() % 48) - 4;
    // Queries are themselves errors between glBegin and glEnd; the rule is checked outside.
    const std::vector<float> before = snapshot();
    const bool queries_ok = fflGetError() == GL_NO_ERROR;
    bool compound = false;  // the call runs other calls: its error may follow their changes
    // The arrays point into this buffer, and draws read at most 64 elements of at most 64
    // bytes' stride from it: the C API reads the caller's memory unchecked, as GL does.
    static double arrays[4096 / sizeof(double) + 8];
    const GLsizei stride = in.byte() % 65;
    switch (op % 53) {
      case 0: fflLightfv(a, b, null ? nullptr : v); break;
      case 1: fflLightiv(a, b, null ? nullptr : iv); break;
      case 2: fflMaterialfv(a, b, null ? nullptr : v); break;
      case 3: fflMaterialiv(a, b, null ? nullptr : iv); break;
      case 4: fflLightModelfv(a, null ? nullptr : v); break;
      case 5: fflLightModeli(a, iv[0]); break;
      case 6: fflEnable(a); break;
      case 7: fflColorMaterial(a, b); break;
      case 8: fflMatrixMode(a); break;
      case 9: fflLoadTransposeMatrixf(null ? nullptr : v); break;
      case 10: fflMultTransposeMatrixd(null ? nullptr : dv); break;
      case 11: fflPushMatrix(); break;
      case 12: fflPopMatrix(); break;
      case 13: fflRotated(dv[0], dv[1], dv[2], dv[3]); break;
      case 14: fflFrustum(dv[0], dv[1], dv[2], dv[3], dv[4], dv[5]); break;
      case 15: fflBegin(a); break;
      case 16: fflEnd(); break;
      case 17: fflVertex3fv(null ? nullptr : v); break;
      case 18: fflVertex4dv(null ? nullptr : dv); break;
      case 19: fflVertex2d(dv[0], dv[1]); break;
      case 20: fflNormal3bv(null ? nullptr : bv); break;
      case 21: fflNormal3sv(null ? nullptr : sv); break;
      case 22: fflNormal3iv(null ? nullptr : iv); break;
      case 23: fflColor4ubv(null ? nullptr : uv); break;
      case 24: fflColor3dv(null ? nullptr : dv); break;
      case 25: fflgluPerspective(dv[0], dv[1], dv[2], dv[3]); break;
      case 26: fflgluLookAt(dv[0], dv[1], dv[2], dv[3], dv[4], dv[5], dv[6], dv[7], dv[8]); break;
      case 27: fflglutSolidSphere(dv[0], count, count); break;
      case 28: fflglutSolidTorus(dv[0], dv[1], count, count); break;
      case 29: fflglutSolidCone(dv[0], dv[1], count, 2); break;
      case 30: fflglutSolidCube(dv[0]); break;
      case 31: fflClearCapture(); break;
      case 32: {
        std::vector<float> out(4 * 64);
        fflLightCaptured(out.data(), null ? nullptr : out.data(), nullptr, out.data(), 64);
        break;
      }
      case 33: fflGetLightiv(a, b, null ? nullptr : iv); break;
      case 34: fflGetFloatv(a, null ? nullptr : v); break;
      case 36: fflNewList(static_cast<GLuint>(iv[0] & 15), a); break;
      case 37: fflEndList(); break;
      case 38: fflCallList(static_cast<GLuint>(iv[1] & 15)); compound = true; break;
      case 39: fflCallLists(count & 7, a, uv); compound = true; break;
      case 40: fflGenLists(count & 63); break;
      case 41: fflDeleteLists(static_cast<GLuint>(iv[2] & 15), count); break;
      case 42: if (null) fflPopAttrib(); else fflPushAttrib(a); break;
      case 43: if (null) fflPopClientAttrib(); else fflPushClientAttrib(a); break;
      case 44:
        fflEnableClientState(a);
        if (uv[0] % 3 == 0) fflVertexPointer(2 + uv[1] % 3, b, stride, arrays);
        if (uv[0] % 3 == 1) fflNormalPointer(b, stride, arrays);
        if (uv[0] % 3 == 2) fflColorPointer(3 + uv[1] % 2, b, stride, arrays);
        break;
      case 45: {
        const GLubyte indices[8] = {GLubyte(uv[0] % 64), GLubyte(uv[1] % 64), GLubyte(uv[2] % 64), GLubyte(uv[3] % 64), 0, 1, 2, 3};
        if (uv[0] % 2) fflDrawArrays(a, count & 31, count & 31);
        else fflDrawElements(a, 8, GL_UNSIGNED_BYTE, indices);
        compound = true;
        break;
      }
      case 46:  // rasterisation state, often with enums GL rejects
        if (uv[0] % 4 == 0) fflDepthFunc(a);
        if (uv[0] % 4 == 1) fflCullFace(a);
        if (uv[0] % 4 == 2) fflPolygonMode(a, b);
        if (uv[0] % 4 == 3) {  // a depth clear under any value (NaN too) and mask
          fflClearDepth(v[2]);
          fflDepthMask(uv[1] & 1);
          fflClear(uv[2] & (GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT));
        }
        break;
      case 47:
        if (uv[0] % 4 == 0) fflScissor(iv[0], iv[1], iv[2], iv[3]);
        if (uv[0] % 4 == 1) fflPointSize(v[0]);
        if (uv[0] % 4 == 2) fflLineWidth(v[1]);
        if (uv[0] % 4 == 3) fflPolygonOffset(v[0], v[1]);
        break;
      case 48: {  // a map of at most 4 x 4 points, strides of at most 16 values: inside `arrays`
        const GLenum targets[] = {GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP2_NORMAL, GL_MAP2_COLOR_4, a};
        static_assert(sizeof arrays >= (3 * 16 + 3 * 16 + 4) * sizeof(float));
        fflMap2f(targets[uv[0] % 5], v[0], v[1], uv[1] % 17, uv[2] % 5, v[2], v[3], uv[3] % 17, uv[1] % 5,
                 null ? nullptr : reinterpret_cast<const GLfloat*>(arrays));
        break;
      }
      case 49:
        fflEnable(uv[0] % 2 ? GL_MAP2_VERTEX_3 : GL_AUTO_NORMAL);
        fflMapGrid2f(count, v[0], v[1], count, v[2], v[3]);
        fflEvalMesh2(uv[1] % 2 ? a : GL_FILL, iv[0] & 7, iv[1] & 15, iv[2] & 7, iv[3] & 15);
        compound = true;
        break;
      case 50: {  // GLU quadrics, with settings GLU rejects now and then
        static GLUquadric* quadric = fflgluNewQuadric();
        fflgluQuadricNormals(quadric, uv[0] % 4 == 3 ? a : GLU_SMOOTH + uv[0] % 3);
        fflgluQuadricOrientation(quadric, uv[1] % 3 == 2 ? b : GLU_OUTSIDE + uv[1] % 2);
        fflgluQuadricDrawStyle(quadric, GLU_POINT + uv[2] % 5);
        if (uv[3] % 4 == 0) fflgluSphere(quadric, dv[0], count, count);
        if (uv[3] % 4 == 1) fflgluCylinder(quadric, dv[0], dv[1], dv[2], count, count);
        if (uv[3] % 4 == 2) fflgluDisk(quadric, dv[0], dv[1], count, count);
        if (uv[3] % 4 == 3) fflgluPartialDisk(quadric, dv[0], dv[1], count, count, dv[2], dv[3]);
        compound = true;
        break;
      }
      case 51: {  // freeglut's shapes
        GLdouble offset[3] = {dv[0], dv[1], dv[2]};
        switch (uv[0] % 8) {
          case 0: fflglutWireSphere(dv[0], count, count); break;
          case 1: fflglutSolidCylinder(dv[0], dv[1], count, count); break;
          case 2: fflglutWireTorus(dv[0], dv[1], count, count); break;
          case 3: fflglutSolidIcosahedron(); break;
          case 4: fflglutWireRhombicDodecahedron(); break;
          case 5: fflglutSolidSierpinskiSponge(count & 3, null ? nullptr : offset, dv[3]); break;
          case 6: fflglutSolidTeacup(dv[0]); break;
          default: fflglutWireTeaspoon(dv[0]); break;
        }
        compound = true;
        break;
      }
      case 52: {  // the other component types of the vertex calls, and glRect
        const GLushort usv[3] = {GLushort(iv[0]), GLushort(iv[1]), GLushort(iv[2])};
        const GLuint uiv[4] = {GLuint(iv[0]), GLuint(iv[1]), GLuint(iv[2]), GLuint(iv[3])};
        switch (uv[0] % 8) {
          case 0: fflVertex3iv(null ? nullptr : iv); break;
          case 1: fflVertex2sv(null ? nullptr : sv); break;
          case 2: fflColor4iv(null ? nullptr : iv); break;
          case 3: fflColor3usv(null ? nullptr : usv); break;
          case 4: fflColor4uiv(null ? nullptr : uiv); break;
          case 5: fflTexCoord3sv(null ? nullptr : sv); break;
          case 6: fflRectiv(null ? nullptr : iv, iv + 2); break;
          default: fflRectd(dv[0], dv[1], dv[2], dv[3]); break;
        }
        break;
      }
      case 35:  // no current context: every call is a no-op, queries give 0
        fflMakeCurrent(nullptr);
        fflLightfv(GL_LIGHT0, GL_AMBIENT, v);
        fflVertex3f(v[0], v[1], v[2]);
        if (fflGetError() != GL_NO_ERROR || fflIsEnabled(GL_LIGHTING) || fflCapturedVertexCount() != 0) __builtin_trap();
        fflMakeCurrent(context);
        break;
    }
    const GLenum error = fflGetError();
    if (queries_ok && !compound && error != GL_NO_ERROR && !same_bits(before, snapshot())) {
      std::fprintf(stderr, "call %d (case %d, args 0x%X 0x%X) raised 0x%X and changed the state\n", step, op % 53, a, b, error);
      __builtin_trap();
    }
    if (fflCapturedVertexCount() > 200'000) fflClearCapture();  // keep one input's memory and time bounded
  }
  fflDestroyContext(context);
  if (fflGetCurrentContext() != nullptr) __builtin_trap();
  return 0;
}

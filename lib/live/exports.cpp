// libffl_gl.so's exported entry points. The GL calls ffl models go to the current context's ffl
// state (live.h); with none (no context current yet, or FFL_LIGHTING=off) they go to the driver.
// Context switches are followed through glXMakeCurrent, glXMakeContextCurrent and eglMakeCurrent;
// glXGetProcAddress, eglGetProcAddress and dlsym return ffl's functions for the names it takes
// over, so that programs and replayers that look GL up at run time (apitrace's glretrace) get
// them too. The version script (exports.map) exports only these.
#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "capi/capi_context.h"
#include "ffl/gl.h"
#include "live/driver.h"
#include "live/live.h"
#include "live/pixels.h"

// Last: X11's headers define None, Bool and Status as macros.
#include <EGL/egl.h>
#include <GL/glx.h>

#define FFL_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

using ffl::live::current;
using ffl::live::LiveContext;

// A driver function that ffl's entry point passes calls to, looked up on first use and counted
// for FFL_LOG.
struct Forward {
  const char* name;
  std::atomic<void*> fn{nullptr};
  std::atomic<std::uint64_t> calls{0};
  explicit Forward(const char* n);
  template <class F>
  F get() {
    calls.fetch_add(1, std::memory_order_relaxed);
    void* f = fn.load(std::memory_order_relaxed);
    if (!f) fn.store(f = ffl::live::real_symbol(name), std::memory_order_relaxed);
    return reinterpret_cast<F>(f);
  }
};
std::vector<Forward*>& forwards() {
  static auto* all = new std::vector<Forward*>;
  return *all;
}
Forward::Forward(const char* n) : name(n) { forwards().push_back(this); }

template <class R>
R none() {
  if constexpr (!std::is_void_v<R>) return R{};
}

// ffl's knowledge of a capability or query, found by asking its context and taking back the
// error an unknown name records.
template <class Ask>
bool ffl_answers(LiveContext* c, Ask ask) {
  ffl::Context& ctx = c->context();
  const GLenum pending = ctx.GetError();
  const std::uint64_t before = ctx.errors_recorded();
  ask(ctx);
  const bool known = ctx.errors_recorded() == before;
  (void)ctx.GetError();
  if (pending != GL_NO_ERROR) ctx.record_error(pending);
  return known;
}
bool ffl_capability(LiveContext* c, GLenum cap) {
  return ffl_answers(c, [&](ffl::Context& ctx) { (void)ctx.IsEnabled(cap); });
}
bool ffl_query(LiveContext* c, GLenum pname) {
  GLint list_state = 0;
  if (ffl::capi_lists(c->capi()).get_list_state(pname, &list_state)) return true;
  GLfloat scratch[16];
  return ffl_answers(c, [&](ffl::Context& ctx) { ctx.GetFloatv(pname, scratch); });
}

const std::unordered_map<std::string, void*>& own_functions();

// A call that ffl handles, with the errors it records put in call order (LiveContext::note_errors).
template <class Call>
auto through_ffl(LiveContext* c, Call call) {
  const std::uint64_t before = c->errors_recorded();
  if constexpr (std::is_void_v<decltype(call())>) {
    call();
    c->note_errors(before);
  } else {
    auto result = call();
    c->note_errors(before);
    return result;
  }
}

// An array call for a texture unit other than the one ffl reads (glClientActiveTexture): the
// texture-coordinate pointer and its enable. Called with the entry point's arguments.
auto for_another_texture_unit(const LiveContext& c, const char* name) {
  return [&c, name](auto... args) {
    if (c.client_active_texture == 0) return false;
    if (!std::strcmp(name, "glTexCoordPointer")) return true;
    if constexpr (sizeof...(args) == 1)
      return std::strstr(name, "ClientState") && ((static_cast<GLenum>(args) == GL_TEXTURE_COORD_ARRAY) && ...);
    return false;
  };
}

// glTexEnv: unit 0's GL_TEXTURE_ENV_MODE is the drawer's (live.h). True when the call goes on to
// the driver too: a compatibility context's fixed fragment stage reads it; a core or ES driver
// has no texture environment.
bool take_tex_env(GLenum target, GLenum pname, GLfloat value) {
  LiveContext* c = current();
  if (!c) return true;
  if (target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_MODE && c->active_texture == 0)
    c->texture_env_mode0 = static_cast<GLenum>(value);
  return c->profile() == ffl::live::Profile::Compatibility;
}

}  // namespace

// ---------------------------------------------------------------- the calls ffl models
#define FFL_FORWARD(R, name, params, args) \
  static Forward forward_##name{#name};    \
  if (auto fn_ = forward_##name.get<R(*) params>()) return fn_ args; \
  return none<R>();

#define FFL_ENTRY(R, name, ffl_name, params, args)                            \
  FFL_EXPORT R name params {                                                  \
    if (LiveContext* c = current()) return through_ffl(c, [&] { return ffl_name args; }); \
    FFL_FORWARD(R, name, params, args)                                        \
  }
// Client-array state: ffl reads arrays in client memory; one in a buffer object is the driver's
// alone. A compatibility driver gets every call as well, for the draws that stay its own.
#define FFL_ARRAY_ENTRY(R, name, ffl_name, params, args)                                   \
  FFL_EXPORT R name params {                                                               \
    LiveContext* c = current();                                                            \
    if (c && for_another_texture_unit(*c, #name) args) {                                    \
      if (c->profile() != ffl::live::Profile::Compatibility) return none<R>();             \
      c = nullptr;                                                                         \
    }                                                                                      \
    if (c) {                                                                               \
      const int slot = array_slot(#name);                                                  \
      if (slot >= 0) c->array_in_buffer[slot] = c->app_array_buffer != 0;                 \
      if (slot < 0 || !c->array_in_buffer[slot]) through_ffl(c, [&] { ffl_name args; });  \
      if (c->profile() != ffl::live::Profile::Compatibility) return none<R>();             \
    }                                                                                      \
    FFL_FORWARD(R, name, params, args)                                                     \
  }
// Array draws: ffl's while it can read the arrays, the driver's otherwise (the program's own
// shader program, arrays or indices in buffer objects), and unlit ones the driver's as
// LiveContext::driver_draws says, but while a list is compiled, which keeps their vertices.
#define FFL_DRAW_ENTRY(R, name, ffl_name, params, args)                                          \
  FFL_EXPORT R name params {                                                                     \
    LiveContext* c = current();                                                                  \
    const bool unlit = c && unlit_for_driver(*c);                                                \
    if (c && !unlit && !c->arrays_need_driver() && !(uses_indices(#name) && c->app_element_buffer != 0)) \
      return through_ffl(c, [&] { return ffl_name args; });                                      \
    if (c && std::strcmp(#name, "glArrayElement") != 0)                                          \
      ++(unlit ? ffl::live::stats().unlit_driver_draws : ffl::live::stats().driver_draws);       \
    FFL_FORWARD(R, name, params, args)                                                           \
  }

namespace {
int array_slot(const char* name) {
  if (!std::strcmp(name, "glVertexPointer")) return 0;
  if (!std::strcmp(name, "glNormalPointer")) return 1;
  if (!std::strcmp(name, "glColorPointer")) return 2;
  if (!std::strcmp(name, "glTexCoordPointer")) return 3;
  return -1;
}
bool uses_indices(const char* name) { return std::strstr(name, "Elements") != nullptr; }
bool unlit_for_driver(LiveContext& c) {
  return c.app_program == 0 && c.driver_draws(c.context()) && !ffl::capi_lists(c.capi()).compiling();
}
}  // namespace

#include "live/entry_points.inc"

// Capabilities and queries: ffl's answer for what it models, the driver's for the rest.
FFL_EXPORT GLboolean glIsEnabled(GLenum cap) {
  if (LiveContext* c = current(); c && ffl_capability(c, cap)) return fflIsEnabled(cap);
  FFL_FORWARD(GLboolean, glIsEnabled, (GLenum), (cap))
}
FFL_EXPORT void glGetFloatv(GLenum pname, GLfloat* v) {
  if (LiveContext* c = current(); c && ffl_query(c, pname)) return fflGetFloatv(pname, v);
  FFL_FORWARD(void, glGetFloatv, (GLenum, GLfloat*), (pname, v))
}
FFL_EXPORT void glGetIntegerv(GLenum pname, GLint* v) {
  if (LiveContext* c = current(); c && ffl_query(c, pname)) return fflGetIntegerv(pname, v);
  FFL_FORWARD(void, glGetIntegerv, (GLenum, GLint*), (pname, v))
}
// GL's error flags over both, in call order: a driver error from before ffl's first, then
// ffl's, then the driver's (GL 2.1 section 2.5 lets each flag be returned in turn).
FFL_EXPORT GLenum glGetError(void) {
  if (LiveContext* c = current()) {
    if (const GLenum e = c->take_earlier_driver_error(); e != GL_NO_ERROR) return e;
    c->ffl_error_taken();
    if (const GLenum e = fflGetError(); e != GL_NO_ERROR) return e;
  }
  FFL_FORWARD(GLenum, glGetError, (), ())
}

// The program's own GL use that decides who draws: its shader programs and buffer objects.
FFL_EXPORT void glUseProgram(GLuint program) {
  if (LiveContext* c = current()) c->app_program = program;
  FFL_FORWARD(void, glUseProgram, (GLuint), (program))
}
FFL_EXPORT void glBindBuffer(GLenum target, GLuint buffer) {
  if (LiveContext* c = current()) {
    if (target == GL_ARRAY_BUFFER) c->app_array_buffer = buffer;
    if (target == GL_ELEMENT_ARRAY_BUFFER) c->app_element_buffer = buffer;
  }
  FFL_FORWARD(void, glBindBuffer, (GLenum, GLuint), (target, buffer))
}
FFL_EXPORT void glBindBufferARB(GLenum target, GLuint buffer) { glBindBuffer(target, buffer); }

// Texture units and unit 0's environment (live.h).
FFL_EXPORT void glActiveTexture(GLenum texture) {
  if (LiveContext* c = current()) c->active_texture = texture - GL_TEXTURE0;
  FFL_FORWARD(void, glActiveTexture, (GLenum), (texture))
}
FFL_EXPORT void glActiveTextureARB(GLenum texture) { glActiveTexture(texture); }
FFL_EXPORT void glClientActiveTexture(GLenum texture) {
  if (LiveContext* c = current()) {
    c->client_active_texture = texture - GL_TEXTURE0;
    if (c->profile() != ffl::live::Profile::Compatibility) return;
  }
  FFL_FORWARD(void, glClientActiveTexture, (GLenum), (texture))
}
FFL_EXPORT void glClientActiveTextureARB(GLenum texture) { glClientActiveTexture(texture); }
// Driver calls that programs put in display lists: ffl's list keeps them in their place, so that
// they run when the list is called, not when it is compiled (DisplayListApi::foreign). Arrays
// are copied: four values for the colours (and the swizzle), one for every other name.
template <class Call>
void in_list_or_now(Call call) {
  if (LiveContext* c = current()) {
    ffl::DisplayListApi& lists = ffl::capi_lists(c->capi());
    if (lists.compiling()) return lists.foreign(call);
  }
  call();
}
void fixed_function_may_change(bool changes) {
  if (LiveContext* c = current(); c && changes) c->fixed_function_changed();
}

template <class T>
std::array<T, 4> copied(GLenum pname, const T* values) {
  const bool four = pname == GL_FOG_COLOR || pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_ENV_COLOR ||
                    pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE || pname == 0x8E46 /* GL_TEXTURE_SWIZZLE_RGBA */;
  std::array<T, 4> v{};
  if (values) std::copy(values, values + (four ? 4 : 1), v.begin());
  return v;
}
// The _THEN forms: when the call runs, `changes` says whether it may change the driver's
// fixed-function state that ffl's programs follow (LiveContext::fixed_function).
#define FFL_LIST_AWARE_THEN(name, params, args, changes)        \
  FFL_EXPORT void name params {                                 \
    static Forward forward{#name};                              \
    auto* fn = forward.get<void(*) params>();                   \
    if (fn) in_list_or_now([=] { fixed_function_may_change(changes); fn args; }); \
  }
#define FFL_LIST_AWARE_V_THEN(name, T, params_head, head, changes) \
  FFL_EXPORT void name(FFL_UNPAREN params_head, const T* v) {    \
    static Forward forward{#name};                              \
    auto* fn = forward.get<void (*)(FFL_UNPAREN params_head, const T*)>(); \
    const std::array<T, 4> copy = copied(pname, v);             \
    if (fn) in_list_or_now([=] { fixed_function_may_change(changes); fn(FFL_UNPAREN head, copy.data()); }); \
  }
#define FFL_LIST_AWARE(name, params, args) FFL_LIST_AWARE_THEN(name, params, args, false)
#define FFL_LIST_AWARE_V(name, T, params_head, head) FFL_LIST_AWARE_V_THEN(name, T, params_head, head, false)
#define FFL_UNPAREN(...) __VA_ARGS__
FFL_LIST_AWARE(glBindTexture, (GLenum target, GLuint texture), (target, texture))
FFL_LIST_AWARE(glTexParameteri, (GLenum target, GLenum pname, GLint param), (target, pname, param))
FFL_LIST_AWARE(glTexParameterf, (GLenum target, GLenum pname, GLfloat param), (target, pname, param))
FFL_LIST_AWARE_V(glTexParameteriv, GLint, (GLenum target, GLenum pname), (target, pname))
FFL_LIST_AWARE_V(glTexParameterfv, GLfloat, (GLenum target, GLenum pname), (target, pname))
FFL_LIST_AWARE(glBlendFunc, (GLenum sfactor, GLenum dfactor), (sfactor, dfactor))
// The alpha test and the fog mode are followed per fragment, where ffl's fragment shader does them.
FFL_LIST_AWARE_THEN(glAlphaFunc, (GLenum func, GLclampf ref), (func, ref), true)
FFL_LIST_AWARE_THEN(glFogf, (GLenum pname, GLfloat param), (pname, param), pname == GL_FOG_MODE)
FFL_LIST_AWARE_THEN(glFogi, (GLenum pname, GLint param), (pname, param), pname == GL_FOG_MODE)
FFL_LIST_AWARE_V_THEN(glFogfv, GLfloat, (GLenum pname), (pname), pname == GL_FOG_MODE)
FFL_LIST_AWARE_V_THEN(glFogiv, GLint, (GLenum pname), (pname), pname == GL_FOG_MODE)
// Per-fragment state and masks.
FFL_LIST_AWARE(glColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a), (r, g, b, a))
FFL_LIST_AWARE(glDepthRange, (GLclampd near_value, GLclampd far_value), (near_value, far_value))
FFL_LIST_AWARE(glStencilFunc, (GLenum func, GLint ref, GLuint mask), (func, ref, mask))
FFL_LIST_AWARE(glStencilOp, (GLenum fail, GLenum zfail, GLenum zpass), (fail, zfail, zpass))
FFL_LIST_AWARE(glStencilMask, (GLuint mask), (mask))
FFL_LIST_AWARE(glClearStencil, (GLint s), (s))
FFL_LIST_AWARE(glBlendColor, (GLclampf r, GLclampf g, GLclampf b, GLclampf a), (r, g, b, a))
FFL_LIST_AWARE(glBlendEquation, (GLenum mode), (mode))
FFL_LIST_AWARE(glLineStipple, (GLint factor, GLushort pattern), (factor, pattern))
FFL_LIST_AWARE(glLogicOp, (GLenum op), (op))
FFL_LIST_AWARE(glHint, (GLenum target, GLenum mode), (target, mode))
FFL_LIST_AWARE(glBlendFuncSeparate, (GLenum sr, GLenum dr, GLenum sa, GLenum da), (sr, dr, sa, da))
FFL_LIST_AWARE(glBlendEquationSeparate, (GLenum rgb, GLenum alpha), (rgb, alpha))
FFL_LIST_AWARE(glStencilFuncSeparate, (GLenum face, GLenum func, GLint ref, GLuint mask), (face, func, ref, mask))
FFL_LIST_AWARE(glStencilOpSeparate, (GLenum face, GLenum fail, GLenum zfail, GLenum zpass), (face, fail, zfail, zpass))
FFL_LIST_AWARE(glStencilMaskSeparate, (GLenum face, GLuint mask), (face, mask))
FFL_LIST_AWARE(glSampleCoverage, (GLclampf value, GLboolean invert), (value, invert))
// Buffers, the accumulation buffer, colour index and the selection name stack.
FFL_LIST_AWARE(glDrawBuffer, (GLenum buffer), (buffer))
FFL_LIST_AWARE(glReadBuffer, (GLenum buffer), (buffer))
FFL_LIST_AWARE(glAccum, (GLenum op, GLfloat value), (op, value))
FFL_LIST_AWARE(glClearAccum, (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a))
FFL_LIST_AWARE(glClearIndex, (GLfloat c), (c))
FFL_LIST_AWARE(glIndexMask, (GLuint mask), (mask))
FFL_LIST_AWARE(glPassThrough, (GLfloat token), (token))
FFL_LIST_AWARE(glInitNames, (), ())
FFL_LIST_AWARE(glLoadName, (GLuint name), (name))
FFL_LIST_AWARE(glPushName, (GLuint name), (name))
FFL_LIST_AWARE(glPopName, (), ())
// Pixel transfer and copies within GL.
FFL_LIST_AWARE(glPixelZoom, (GLfloat x, GLfloat y), (x, y))
FFL_LIST_AWARE(glPixelTransferf, (GLenum pname, GLfloat param), (pname, param))
FFL_LIST_AWARE(glPixelTransferi, (GLenum pname, GLint param), (pname, param))
FFL_LIST_AWARE(glCopyPixels, (GLint x, GLint y, GLsizei w, GLsizei h, GLenum type), (x, y, w, h, type))
FFL_LIST_AWARE(glCopyTexImage1D, (GLenum target, GLint level, GLenum internal_format, GLint x, GLint y, GLsizei w, GLint border),
               (target, level, internal_format, x, y, w, border))
FFL_LIST_AWARE(glCopyTexImage2D,
               (GLenum target, GLint level, GLenum internal_format, GLint x, GLint y, GLsizei w, GLsizei h, GLint border),
               (target, level, internal_format, x, y, w, h, border))
FFL_LIST_AWARE(glCopyTexSubImage1D, (GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei w),
               (target, level, xoffset, x, y, w))
FFL_LIST_AWARE(glCopyTexSubImage2D,
               (GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei w, GLsizei h),
               (target, level, xoffset, yoffset, x, y, w, h))
// Texture coordinate generation reaches the driver, in its place in a list, and ffl's vertex
// stages do it from the driver's modes and GLSL 1.20's planes.
FFL_LIST_AWARE_THEN(glTexGeni, (GLenum coord, GLenum pname, GLint param), (coord, pname, param), pname == GL_TEXTURE_GEN_MODE)
FFL_LIST_AWARE_THEN(glTexGenf, (GLenum coord, GLenum pname, GLfloat param), (coord, pname, param), pname == GL_TEXTURE_GEN_MODE)
FFL_LIST_AWARE_THEN(glTexGend, (GLenum coord, GLenum pname, GLdouble param), (coord, pname, param), pname == GL_TEXTURE_GEN_MODE)
FFL_LIST_AWARE_V_THEN(glTexGeniv, GLint, (GLenum coord, GLenum pname), (coord, pname), pname == GL_TEXTURE_GEN_MODE)
FFL_LIST_AWARE_V_THEN(glTexGenfv, GLfloat, (GLenum coord, GLenum pname), (coord, pname), pname == GL_TEXTURE_GEN_MODE)
FFL_LIST_AWARE_V_THEN(glTexGendv, GLdouble, (GLenum coord, GLenum pname), (coord, pname), pname == GL_TEXTURE_GEN_MODE)
// The raster position takes the modelview, projection and current colour of when it runs.
#define FFL_LIST_AWARE_N(name, T, n)                                 \
  FFL_EXPORT void name(const T* v) {                                 \
    static Forward forward{#name};                                   \
    auto* fn = forward.get<void (*)(const T*)>();                    \
    std::array<T, n> copy{};                                         \
    if (v) std::copy(v, v + n, copy.begin());                        \
    const bool given = v != nullptr;                                 \
    if (fn) in_list_or_now([=] { fn(given ? copy.data() : nullptr); }); \
  }
#define FFL_RASTER_POS(T, suffix)                                                                     \
  FFL_LIST_AWARE(glRasterPos2##suffix, (T x, T y), (x, y))                                             \
  FFL_LIST_AWARE(glRasterPos3##suffix, (T x, T y, T z), (x, y, z))                                    \
  FFL_LIST_AWARE(glRasterPos4##suffix, (T x, T y, T z, T w), (x, y, z, w))                             \
  FFL_LIST_AWARE_N(glRasterPos2##suffix##v, T, 2)                                                      \
  FFL_LIST_AWARE_N(glRasterPos3##suffix##v, T, 3)                                                      \
  FFL_LIST_AWARE_N(glRasterPos4##suffix##v, T, 4)
FFL_RASTER_POS(GLfloat, f)
FFL_RASTER_POS(GLdouble, d)
FFL_RASTER_POS(GLint, i)
FFL_RASTER_POS(GLshort, s)
#undef FFL_RASTER_POS

// Pixels in a list are unpacked as GL says, under the pixel-store state of when the call is
// compiled: ffl copies them then into tight rows (pixels.h) and hands them over under that
// layout, putting the program's unpacking back after. Pixels in a pixel unpack buffer are an
// offset into it, and a proxy texture is only a question: those calls run at once.
namespace {
bool proxy_texture(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP ||
         target == GL_PROXY_TEXTURE_1D_ARRAY || target == GL_PROXY_TEXTURE_RECTANGLE;
}
// `call(pixels)` in its place in a list being compiled, with `copy(unpacking)`'s tight copy of
// the pixels; at once where there is no list, the data is not client memory, or the layout is
// one ffl cannot copy (`copy` gives nullopt).
template <class Copy, class Call>
void pixels_in_list_or_now(bool compiled, const void* pixels, Copy copy, Call call) {
  LiveContext* c = current();
  if (!compiled || !c || !ffl::capi_lists(c->capi()).compiling() || ffl::live::unpack_buffer_bound()) return call(pixels);
  std::optional<std::vector<GLubyte>> rows = copy(ffl::live::driver_unpack());
  if (!rows) return call(pixels);
  const bool given = pixels != nullptr;
  in_list_or_now([=, rows = std::move(*rows)] { ffl::live::with_tight_unpack([&] { call(given ? rows.data() : nullptr); }); });
}
// The copy of an image of `format` and `type`, for pixels_in_list_or_now.
auto image_copy(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
  return [=](const ffl::live::UnpackState& u) { return ffl::live::tight_image(width, height, format, type, pixels, u); };
}
}  // namespace
FFL_EXPORT void glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove,
                         const GLubyte* bitmap) {
  static Forward forward{"glBitmap"};
  auto* fn = forward.get<void (*)(GLsizei, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, const GLubyte*)>();
  if (!fn) return;
  pixels_in_list_or_now(
      true, bitmap,
      [=](const ffl::live::UnpackState& u) { return std::optional(ffl::live::tight_bitmap(width, height, bitmap, u)); },
      [=](const void* p) { fn(width, height, xorig, yorig, xmove, ymove, static_cast<const GLubyte*>(p)); });
}
FFL_EXPORT void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
  static Forward forward{"glDrawPixels"};
  auto* fn = forward.get<void (*)(GLsizei, GLsizei, GLenum, GLenum, const void*)>();
  if (fn)
    pixels_in_list_or_now(true, pixels, image_copy(width, height, format, type, pixels),
                          [=](const void* p) { fn(width, height, format, type, p); });
}
FFL_EXPORT void glTexImage1D(GLenum target, GLint level, GLint internal_format, GLsizei width, GLint border, GLenum format,
                             GLenum type, const void* pixels) {
  static Forward forward{"glTexImage1D"};
  auto* fn = forward.get<void (*)(GLenum, GLint, GLint, GLsizei, GLint, GLenum, GLenum, const void*)>();
  if (fn)
    pixels_in_list_or_now(!proxy_texture(target), pixels, image_copy(width, 1, format, type, pixels),
                          [=](const void* p) { fn(target, level, internal_format, width, border, format, type, p); });
}
FFL_EXPORT void glTexImage2D(GLenum target, GLint level, GLint internal_format, GLsizei width, GLsizei height,
                             GLint border, GLenum format, GLenum type, const void* pixels) {
  static Forward forward{"glTexImage2D"};
  auto* fn = forward.get<void (*)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void*)>();
  if (fn)
    pixels_in_list_or_now(!proxy_texture(target), pixels, image_copy(width, height, format, type, pixels),
                          [=](const void* p) { fn(target, level, internal_format, width, height, border, format, type, p); });
}
FFL_EXPORT void glTexSubImage1D(GLenum target, GLint level, GLint x, GLsizei width, GLenum format, GLenum type,
                                const void* pixels) {
  static Forward forward{"glTexSubImage1D"};
  auto* fn = forward.get<void (*)(GLenum, GLint, GLint, GLsizei, GLenum, GLenum, const void*)>();
  if (fn)
    pixels_in_list_or_now(true, pixels, image_copy(width, 1, format, type, pixels),
                          [=](const void* p) { fn(target, level, x, width, format, type, p); });
}
FFL_EXPORT void glTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                                GLenum type, const void* pixels) {
  static Forward forward{"glTexSubImage2D"};
  auto* fn = forward.get<void (*)(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, const void*)>();
  if (fn)
    pixels_in_list_or_now(true, pixels, image_copy(width, height, format, type, pixels),
                          [=](const void* p) { fn(target, level, x, y, width, height, format, type, p); });
}
// A pixel map of `size` values, copied.
#define FFL_PIXEL_MAP(name, T)                                                 \
  FFL_EXPORT void name(GLenum map, GLsizei size, const T* values) {            \
    static Forward forward{#name};                                             \
    auto* fn = forward.get<void (*)(GLenum, GLsizei, const T*)>();             \
    std::vector<T> copy;                                                       \
    if (values && size > 0) copy.assign(values, values + size);                \
    const bool given = values != nullptr;                                      \
    if (fn) in_list_or_now([=] { fn(map, size, given ? copy.data() : nullptr); }); \
  }
FFL_PIXEL_MAP(glPixelMapfv, GLfloat)
FFL_PIXEL_MAP(glPixelMapuiv, GLuint)
FFL_PIXEL_MAP(glPixelMapusv, GLushort)
#undef FFL_PIXEL_MAP

// The 32 x 32 stipple, copied as GL's default unpacking lays it out (128 bytes); a list that
// runs under other pixel-store settings than it was compiled under unpacks it under those.
FFL_EXPORT void glPolygonStipple(const GLubyte* mask) {
  static Forward forward{"glPolygonStipple"};
  auto* fn = forward.get<void (*)(const GLubyte*)>();
  std::array<GLubyte, 128> copy{};
  if (mask) std::copy(mask, mask + copy.size(), copy.begin());
  const bool given = mask != nullptr;
  if (fn) in_list_or_now([=] { fn(given ? copy.data() : nullptr); });
}

// Capabilities ffl does not model (GL_FOG, GL_CLIP_PLANEi, GL_BLEND, ...) go to the driver, in
// their place in a display list; the fixed fragment stage's reads are asked again after them.
void driver_enable(GLenum cap, bool on) {
  static Forward enable{"glEnable"}, disable{"glDisable"};
  auto* fn = (on ? enable : disable).get<void (*)(GLenum)>();
  if (!fn) return;
  in_list_or_now([=] {
    if (LiveContext* c = current(); c && LiveContext::fixed_function_enable(cap)) c->fixed_function_changed();
    fn(cap);
  });
}
FFL_EXPORT void glEnable(GLenum cap) {
  if (LiveContext* c = current(); c && ffl_capability(c, cap)) return through_ffl(c, [&] { fflEnable(cap); });
  driver_enable(cap, true);
}
FFL_EXPORT void glDisable(GLenum cap) {
  if (LiveContext* c = current(); c && ffl_capability(c, cap)) return through_ffl(c, [&] { fflDisable(cap); });
  driver_enable(cap, false);
}
// A clip plane takes the modelview current when the call runs: in a list, when the list runs.
FFL_EXPORT void glClipPlane(GLenum plane, const GLdouble* equation) {
  static Forward forward{"glClipPlane"};
  auto* fn = forward.get<void (*)(GLenum, const GLdouble*)>();
  std::array<GLdouble, 4> copy{};
  if (equation) std::copy(equation, equation + 4, copy.begin());
  const bool given = equation != nullptr;
  if (fn) in_list_or_now([=] { fn(plane, given ? copy.data() : nullptr); });
}

// The provoking vertex convention, which decides how flat primitives may be merged into
// triangles (LiveDrawer::draw_kept_run): noted as the call runs, in a list too.
#define FFL_PROVOKING_VERTEX(name)                                                        \
  FFL_EXPORT void name(GLenum mode) {                                                     \
    static Forward forward{#name};                                                       \
    auto* fn = forward.get<void (*)(GLenum)>();                                          \
    in_list_or_now([=] {                                                                 \
      if (LiveContext* c = current(); c && (mode == GL_FIRST_VERTEX_CONVENTION || mode == GL_LAST_VERTEX_CONVENTION)) \
        c->first_vertex_convention = mode == GL_FIRST_VERTEX_CONVENTION;                 \
      if (fn) fn(mode);                                                                  \
    });                                                                                  \
  }
FFL_PROVOKING_VERTEX(glProvokingVertex)
FFL_PROVOKING_VERTEX(glProvokingVertexEXT)
#undef FFL_PROVOKING_VERTEX

// glTexEnv, in lists too: unit 0's mode is taken as the call runs (take_tex_env).
#define FFL_TEX_ENV(name, T, value)                                                           \
  FFL_EXPORT void name(GLenum target, GLenum pname, T param) {                                 \
    static Forward forward{#name};                                                            \
    auto* fn = forward.get<void (*)(GLenum, GLenum, T)>();                                    \
    in_list_or_now([=] {                                                                      \
      if (take_tex_env(target, pname, static_cast<GLfloat>(value)) && fn) fn(target, pname, param); \
    });                                                                                       \
  }
FFL_TEX_ENV(glTexEnvi, GLint, param)
FFL_TEX_ENV(glTexEnvf, GLfloat, param)
#undef FFL_TEX_ENV
FFL_EXPORT void glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  static Forward forward{"glTexEnviv"};
  auto* fn = forward.get<void (*)(GLenum, GLenum, const GLint*)>();
  const std::array<GLint, 4> copy = copied(pname, params);
  in_list_or_now([=] {
    if (take_tex_env(target, pname, static_cast<GLfloat>(copy[0])) && fn) fn(target, pname, copy.data());
  });
}
FFL_EXPORT void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  static Forward forward{"glTexEnvfv"};
  auto* fn = forward.get<void (*)(GLenum, GLenum, const GLfloat*)>();
  const std::array<GLfloat, 4> copy = copied(pname, params);
  in_list_or_now([=] {
    if (take_tex_env(target, pname, copy[0]) && fn) fn(target, pname, copy.data());
  });
}
// glMultiTexCoord: unit 0's coordinates are ffl's, as glTexCoord's; the other units' go to the
// driver, in their place in a display list, and as they run, to the context too, which carries
// them with each vertex of a lit primitive (LiveContext::set_other_texcoord).
template <class... C>
glm::vec4 texcoord_of(C... c) {
  float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  int i = 0;
  ((v[i++] = static_cast<float>(c)), ...);
  return {v[0], v[1], v[2], v[3]};
}
template <class T, std::size_t n>
glm::vec4 texcoord_of_array(const std::array<T, n>& c) {
  return std::apply([](auto... e) { return texcoord_of(e...); }, c);
}
void note_other_texcoord(GLenum target, const glm::vec4& coord) {
  if (LiveContext* c = current(); c && target > GL_TEXTURE0 && target <= GL_TEXTURE3) c->set_other_texcoord(target - GL_TEXTURE0, coord);
}
#define FFL_MULTI_TEX_COORD(name, ffl_name, params, args)                                \
  FFL_EXPORT void name(GLenum target, FFL_UNPAREN params) {                              \
    if (LiveContext* c = current(); c && target == GL_TEXTURE0) return through_ffl(c, [&] { ffl_name args; }); \
    static Forward forward{#name};                                                       \
    auto* fn = forward.get<void (*)(GLenum, FFL_UNPAREN params)>();                      \
    const glm::vec4 coord = texcoord_of args;                                            \
    if (fn) in_list_or_now([=] { note_other_texcoord(target, coord); fn(target, FFL_UNPAREN args); }); \
  }
#define FFL_MULTI_TEX_COORD_V(name, ffl_name, T, n)                                      \
  FFL_EXPORT void name(GLenum target, const T* v) {                                      \
    if (LiveContext* c = current(); c && target == GL_TEXTURE0) return through_ffl(c, [&] { ffl_name(v); }); \
    static Forward forward{#name};                                                       \
    auto* fn = forward.get<void (*)(GLenum, const T*)>();                                \
    std::array<T, n> copy{};                                                             \
    if (v) std::copy(v, v + n, copy.begin());                                            \
    const bool given = v != nullptr;                                                     \
    const glm::vec4 coord = texcoord_of_array(copy);                                     \
    if (fn) in_list_or_now([=] { if (given) note_other_texcoord(target, coord); fn(target, given ? copy.data() : nullptr); }); \
  }
// Each form of glMultiTexCoord: its suffix, component type and count, parameters and arguments.
#define FFL_MULTI_TEX_COORD_FORMS(X)                                                                   \
  X(1s, GLshort, 1, (GLshort s), (s))                                                                  \
  X(1i, GLint, 1, (GLint s), (s))                                                                      \
  X(1f, GLfloat, 1, (GLfloat s), (s))                                                                  \
  X(1d, GLdouble, 1, (GLdouble s), (s))                                                                \
  X(2s, GLshort, 2, (GLshort s, GLshort t), (s, t))                                                    \
  X(2i, GLint, 2, (GLint s, GLint t), (s, t))                                                          \
  X(2f, GLfloat, 2, (GLfloat s, GLfloat t), (s, t))                                                    \
  X(2d, GLdouble, 2, (GLdouble s, GLdouble t), (s, t))                                                 \
  X(3s, GLshort, 3, (GLshort s, GLshort t, GLshort r), (s, t, r))                                      \
  X(3i, GLint, 3, (GLint s, GLint t, GLint r), (s, t, r))                                              \
  X(3f, GLfloat, 3, (GLfloat s, GLfloat t, GLfloat r), (s, t, r))                                      \
  X(3d, GLdouble, 3, (GLdouble s, GLdouble t, GLdouble r), (s, t, r))                                  \
  X(4s, GLshort, 4, (GLshort s, GLshort t, GLshort r, GLshort q), (s, t, r, q))                        \
  X(4i, GLint, 4, (GLint s, GLint t, GLint r, GLint q), (s, t, r, q))                                  \
  X(4f, GLfloat, 4, (GLfloat s, GLfloat t, GLfloat r, GLfloat q), (s, t, r, q))                        \
  X(4d, GLdouble, 4, (GLdouble s, GLdouble t, GLdouble r, GLdouble q), (s, t, r, q))
// The four names of a form: with and without v, with and without ARB.
#define FFL_MULTI_TEX_COORD_ALL(suffix, T, n, params, args)                                   \
  FFL_MULTI_TEX_COORD(glMultiTexCoord##suffix, fflTexCoord##suffix, params, args)              \
  FFL_MULTI_TEX_COORD(glMultiTexCoord##suffix##ARB, fflTexCoord##suffix, params, args)         \
  FFL_MULTI_TEX_COORD_V(glMultiTexCoord##suffix##v, fflTexCoord##suffix##v, T, n)             \
  FFL_MULTI_TEX_COORD_V(glMultiTexCoord##suffix##vARB, fflTexCoord##suffix##v, T, n)
FFL_MULTI_TEX_COORD_FORMS(FFL_MULTI_TEX_COORD_ALL)
#undef FFL_MULTI_TEX_COORD_ALL
#undef FFL_MULTI_TEX_COORD
#undef FFL_MULTI_TEX_COORD_V
FFL_EXPORT void glUseProgramObjectARB(GLhandleARB program) { glUseProgram(program); }

// ---------------------------------------------------------------- contexts and frames
FFL_EXPORT Bool glXMakeCurrent(Display* dpy, GLXDrawable drawable, GLXContext ctx) {
  static Forward f{"glXMakeCurrent"};
  const Bool ok = f.get<Bool (*)(Display*, GLXDrawable, GLXContext)>()(dpy, drawable, ctx);
  if (ok) ffl::live::make_current(ctx);
  return ok;
}
FFL_EXPORT Bool glXMakeContextCurrent(Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx) {
  static Forward f{"glXMakeContextCurrent"};
  const Bool ok = f.get<Bool (*)(Display*, GLXDrawable, GLXDrawable, GLXContext)>()(dpy, draw, read, ctx);
  if (ok) ffl::live::make_current(ctx);
  return ok;
}
FFL_EXPORT void glXDestroyContext(Display* dpy, GLXContext ctx) {
  ffl::live::forget_context(ctx);
  static Forward f{"glXDestroyContext"};
  f.get<void (*)(Display*, GLXContext)>()(dpy, ctx);
}
FFL_EXPORT void glXSwapBuffers(Display* dpy, GLXDrawable drawable) {
  ++ffl::live::stats().frames;
  static Forward f{"glXSwapBuffers"};
  f.get<void (*)(Display*, GLXDrawable)>()(dpy, drawable);
}
FFL_EXPORT EGLBoolean eglMakeCurrent(EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx) {
  static Forward f{"eglMakeCurrent"};
  const EGLBoolean ok = f.get<EGLBoolean (*)(EGLDisplay, EGLSurface, EGLSurface, EGLContext)>()(dpy, draw, read, ctx);
  if (ok) ffl::live::make_current(ctx == EGL_NO_CONTEXT ? nullptr : ctx);
  return ok;
}
FFL_EXPORT EGLBoolean eglDestroyContext(EGLDisplay dpy, EGLContext ctx) {
  ffl::live::forget_context(ctx);
  static Forward f{"eglDestroyContext"};
  return f.get<EGLBoolean (*)(EGLDisplay, EGLContext)>()(dpy, ctx);
}
FFL_EXPORT EGLBoolean eglSwapBuffers(EGLDisplay dpy, EGLSurface surface) {
  ++ffl::live::stats().frames;
  static Forward f{"eglSwapBuffers"};
  return f.get<EGLBoolean (*)(EGLDisplay, EGLSurface)>()(dpy, surface);
}

// ---------------------------------------------------------------- run-time lookups
namespace {
const std::unordered_map<std::string, void*>& own_functions() {
  static const auto* table = new std::unordered_map<std::string, void*>{
#define FFL_OWN(R, name, ffl_name, params, args) {#name, reinterpret_cast<void*>(&name)},
#undef FFL_ENTRY
#undef FFL_ARRAY_ENTRY
#undef FFL_DRAW_ENTRY
#define FFL_ENTRY FFL_OWN
#define FFL_ARRAY_ENTRY FFL_OWN
#define FFL_DRAW_ENTRY FFL_OWN
#include "live/entry_points.inc"
#define FFL_OWN_NAMED(name) {#name, reinterpret_cast<void*>(&name)},
      FFL_OWN_NAMED(glEnable) FFL_OWN_NAMED(glDisable) FFL_OWN_NAMED(glIsEnabled) FFL_OWN_NAMED(glGetFloatv)
      FFL_OWN_NAMED(glGetIntegerv) FFL_OWN_NAMED(glGetError) FFL_OWN_NAMED(glUseProgram) FFL_OWN_NAMED(glBindBuffer)
      FFL_OWN_NAMED(glBindBufferARB) FFL_OWN_NAMED(glUseProgramObjectARB) FFL_OWN_NAMED(glXMakeCurrent)
      FFL_OWN_NAMED(glXMakeContextCurrent) FFL_OWN_NAMED(glXDestroyContext) FFL_OWN_NAMED(glXSwapBuffers)
      FFL_OWN_NAMED(eglMakeCurrent) FFL_OWN_NAMED(eglDestroyContext) FFL_OWN_NAMED(eglSwapBuffers)
      FFL_OWN_NAMED(glActiveTexture) FFL_OWN_NAMED(glActiveTextureARB) FFL_OWN_NAMED(glClientActiveTexture)
      FFL_OWN_NAMED(glClientActiveTextureARB) FFL_OWN_NAMED(glTexEnvi) FFL_OWN_NAMED(glTexEnvf) FFL_OWN_NAMED(glTexEnviv)
      FFL_OWN_NAMED(glTexEnvfv) FFL_OWN_NAMED(glBindTexture) FFL_OWN_NAMED(glTexParameteri) FFL_OWN_NAMED(glTexParameterf)
      FFL_OWN_NAMED(glTexParameteriv) FFL_OWN_NAMED(glTexParameterfv) FFL_OWN_NAMED(glBlendFunc) FFL_OWN_NAMED(glAlphaFunc)
      FFL_OWN_NAMED(glFogf) FFL_OWN_NAMED(glFogi) FFL_OWN_NAMED(glFogfv) FFL_OWN_NAMED(glFogiv) FFL_OWN_NAMED(glClipPlane)
      FFL_OWN_NAMED(glProvokingVertex) FFL_OWN_NAMED(glProvokingVertexEXT) FFL_OWN_NAMED(glColorMask)
      FFL_OWN_NAMED(glDepthRange) FFL_OWN_NAMED(glStencilFunc) FFL_OWN_NAMED(glStencilOp) FFL_OWN_NAMED(glStencilMask)
      FFL_OWN_NAMED(glClearStencil) FFL_OWN_NAMED(glBlendColor) FFL_OWN_NAMED(glBlendEquation) FFL_OWN_NAMED(glLineStipple)
      FFL_OWN_NAMED(glPolygonStipple) FFL_OWN_NAMED(glBitmap) FFL_OWN_NAMED(glDrawPixels) FFL_OWN_NAMED(glTexImage1D)
      FFL_OWN_NAMED(glTexImage2D) FFL_OWN_NAMED(glTexSubImage1D) FFL_OWN_NAMED(glTexSubImage2D) FFL_OWN_NAMED(glPixelMapfv)
      FFL_OWN_NAMED(glPixelMapuiv) FFL_OWN_NAMED(glPixelMapusv) FFL_OWN_NAMED(glLogicOp) FFL_OWN_NAMED(glHint)
      FFL_OWN_NAMED(glBlendFuncSeparate) FFL_OWN_NAMED(glBlendEquationSeparate) FFL_OWN_NAMED(glStencilFuncSeparate)
      FFL_OWN_NAMED(glStencilOpSeparate) FFL_OWN_NAMED(glStencilMaskSeparate) FFL_OWN_NAMED(glSampleCoverage)
      FFL_OWN_NAMED(glDrawBuffer) FFL_OWN_NAMED(glReadBuffer) FFL_OWN_NAMED(glAccum) FFL_OWN_NAMED(glClearAccum)
      FFL_OWN_NAMED(glClearIndex) FFL_OWN_NAMED(glIndexMask) FFL_OWN_NAMED(glPassThrough) FFL_OWN_NAMED(glInitNames)
      FFL_OWN_NAMED(glLoadName) FFL_OWN_NAMED(glPushName) FFL_OWN_NAMED(glPopName) FFL_OWN_NAMED(glPixelZoom)
      FFL_OWN_NAMED(glPixelTransferf) FFL_OWN_NAMED(glPixelTransferi) FFL_OWN_NAMED(glCopyPixels)
      FFL_OWN_NAMED(glCopyTexImage1D) FFL_OWN_NAMED(glCopyTexImage2D) FFL_OWN_NAMED(glCopyTexSubImage1D)
      FFL_OWN_NAMED(glCopyTexSubImage2D) FFL_OWN_NAMED(glTexGeni) FFL_OWN_NAMED(glTexGenf) FFL_OWN_NAMED(glTexGend)
      FFL_OWN_NAMED(glTexGeniv) FFL_OWN_NAMED(glTexGenfv) FFL_OWN_NAMED(glTexGendv)
#define FFL_MULTI_TEX_COORD_NAMED(suffix, T, n, params, args)                                              \
  FFL_OWN_NAMED(glMultiTexCoord##suffix) FFL_OWN_NAMED(glMultiTexCoord##suffix##ARB)                         \
  FFL_OWN_NAMED(glMultiTexCoord##suffix##v) FFL_OWN_NAMED(glMultiTexCoord##suffix##vARB)
      FFL_MULTI_TEX_COORD_FORMS(FFL_MULTI_TEX_COORD_NAMED)
#undef FFL_MULTI_TEX_COORD_NAMED
#undef FFL_MULTI_TEX_COORD_FORMS
#define FFL_RASTER_POS_NAMED(suffix)                                                              \
  FFL_OWN_NAMED(glRasterPos2##suffix) FFL_OWN_NAMED(glRasterPos3##suffix) FFL_OWN_NAMED(glRasterPos4##suffix) \
  FFL_OWN_NAMED(glRasterPos2##suffix##v) FFL_OWN_NAMED(glRasterPos3##suffix##v) FFL_OWN_NAMED(glRasterPos4##suffix##v)
      FFL_RASTER_POS_NAMED(f) FFL_RASTER_POS_NAMED(d) FFL_RASTER_POS_NAMED(i) FFL_RASTER_POS_NAMED(s)
#undef FFL_RASTER_POS_NAMED
  };
  return *table;
}
void* own_function(const char* name) {
  if (!name || ffl::live::live_mode() == ffl::live::LiveMode::Off) return nullptr;
  auto it = own_functions().find(name);
  return it == own_functions().end() ? nullptr : it->second;
}
}  // namespace

FFL_EXPORT __GLXextFuncPtr glXGetProcAddressARB(const GLubyte* name) {
  if (void* own = own_function(reinterpret_cast<const char*>(name))) return reinterpret_cast<__GLXextFuncPtr>(own);
  static Forward f{"glXGetProcAddressARB"};
  auto real = f.get<__GLXextFuncPtr (*)(const GLubyte*)>();
  return real ? real(name) : nullptr;
}
FFL_EXPORT __GLXextFuncPtr glXGetProcAddress(const GLubyte* name) { return glXGetProcAddressARB(name); }
FFL_EXPORT __eglMustCastToProperFunctionPointerType eglGetProcAddress(const char* name) {
  if (void* own = own_function(name)) return reinterpret_cast<__eglMustCastToProperFunctionPointerType>(own);
  static Forward f{"eglGetProcAddress"};
  auto real = f.get<__eglMustCastToProperFunctionPointerType (*)(const char*)>();
  return real ? real(name) : nullptr;
}
// A GL name looked up in any library that has it gives ffl's function instead. RTLD_NEXT
// lookups depend on who calls: those go on to glibc as a sibling call (a jump, optimised builds
// only), so that glibc sees the original caller's return address.
FFL_EXPORT void* dlsym(void* handle, const char* name) {
  if (handle != RTLD_NEXT) {
    void* found = ffl::live::real_dlsym(handle, name);
    if (found && (name[0] == 'g' || name[0] == 'e'))
      if (void* own = own_function(name)) return own;
    return found;
  }
  return ffl::live::glibc_dlsym()(handle, name);
}

// ---------------------------------------------------------------- FFL_LOG
namespace {
const char* mode_label() {
  switch (ffl::live::live_mode()) {
    case ffl::live::LiveMode::PerVertex: return "per-vertex";
    case ffl::live::LiveMode::PerFragment: return "per-fragment";
    case ffl::live::LiveMode::Cpu: return "cpu";
    case ffl::live::LiveMode::Off: return "off";
  }
  return "?";
}
void print_log() {
  ffl::live::LiveStats& s = ffl::live::stats();
  std::fprintf(stderr,
               "libffl_gl: FFL_LIGHTING=%s, %llu frames: %llu draws (%llu vertices) drawn by ffl, %llu left to the driver "
               "(and %llu unlit, by its fixed function); "
               "%llu programs compiled (%llu after the first frame) for %zu keys; %llu uniform uploads\n",
               mode_label(), static_cast<unsigned long long>(s.frames.load()), static_cast<unsigned long long>(s.draws.load()),
               static_cast<unsigned long long>(s.vertices.load()), static_cast<unsigned long long>(s.driver_draws.load()),
               static_cast<unsigned long long>(s.unlit_driver_draws.load()),
               static_cast<unsigned long long>(s.programs.load()), static_cast<unsigned long long>(s.programs_after_first_frame.load()),
               s.keys.size(), static_cast<unsigned long long>(s.uniform_uploads.load()));
  std::string line;
  for (const Forward* f : forwards())
    if (const auto n = f->calls.load()) {
      line += ' ';
      line += f->name;
      line += ' ';
      line += std::to_string(n);
    }
  ffl::live::append_stub_calls(line);
  std::fprintf(stderr, "libffl_gl: calls passed to %s:%s\n", ffl::live::real_libgl_path().c_str(), line.empty() ? " none" : line.c_str());
}
__attribute__((constructor)) void register_log() {
  const char* log = std::getenv("FFL_LOG");
  if (log && *log && std::strcmp(log, "0") != 0) std::atexit(print_log);
}
}  // namespace

// The live libGL's per-context state: LiveApi stands between ffl's display lists and its
// Context, passing each accepted call on to the driver as well where the driver needs it, and
// LiveContext draws each primitive as it ends.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unordered_map>

#include "capi/capi_context.h"
#include "ffl/key.h"
#include "live/driver.h"
#include "live/live.h"

namespace ffl::live {

LiveMode live_mode() {
  static const LiveMode mode = [] {
    const char* env = std::getenv("FFL_LIGHTING");
    const std::string v = env ? env : "";
    if (v.empty() || v == "per-vertex") return LiveMode::PerVertex;
    if (v == "per-fragment") return LiveMode::PerFragment;
    if (v == "cpu") return LiveMode::Cpu;
    if (v == "off") return LiveMode::Off;
    std::fprintf(stderr, "libffl_gl: FFL_LIGHTING=%s is not per-vertex, per-fragment, cpu or off; using per-vertex\n", v.c_str());
    return LiveMode::PerVertex;
  }();
  return mode;
}

void LiveStats::forward(const char* name) {
  std::lock_guard lock(mutex);
  ++forwarded[name];
}
void LiveStats::key(const ShadingKey& k) {
  std::lock_guard lock(mutex);
  keys.insert(k.words());
}
LiveStats& stats() {
  static LiveStats* s = new LiveStats;  // never destroyed: the exit log reads it last
  return *s;
}

namespace {

// The driver's function `name` of type F, looked up once per call site.
#define FFL_DRIVER(name, F) ([]() { static const auto fn_ = reinterpret_cast<F>(real_symbol(name)); return fn_; }())
// Calls the driver's `name` with the arguments if it has it.
#define FFL_ALSO(name, F, ...) \
  do {                                                  \
    if (auto fn_ = FFL_DRIVER(name, F)) fn_(__VA_ARGS__); \
  } while (0)

bool texture_target(GLenum cap) {
  return cap == GL_TEXTURE_1D || cap == GL_TEXTURE_2D || cap == GL_TEXTURE_3D || cap == GL_TEXTURE_CUBE_MAP;
}

bool core_capability(GLenum cap) {
  switch (cap) {
    case GL_DEPTH_TEST: case GL_CULL_FACE: case GL_SCISSOR_TEST: case GL_POLYGON_OFFSET_FILL: case GL_POLYGON_OFFSET_LINE:
    case GL_POLYGON_OFFSET_POINT: case GL_BLEND: case GL_STENCIL_TEST: case GL_DITHER: case GL_MULTISAMPLE:
      return true;
    default:
      return false;
  }
}

}  // namespace

// Each call reaches ffl's Context; when the Context accepted it, and the driver keeps that state
// too, the driver gets it as well. A compatibility context gets every state call (its fixed
// fragment stage, glRasterPos, glBitmap and the program's own draws read them); a core or ES
// context only what it has (depth, culling, scissor, viewport, offsets, clears).
class LiveApi final : public GlApi {
 public:
  LiveApi(Context& ctx, Profile profile, LiveContext& owner)
      : ctx_(ctx), compat_(profile == Profile::Compatibility), es_(profile == Profile::Es), owner_(owner) {}

  // True between glBegin and glEnd of a primitive the driver draws (LiveContext::driver_draws):
  // its vertices go to the driver, and ffl does not draw it.
  bool passing_through() const { return passing_through_; }

  void Enable(GLenum cap) override { enable(cap, true); }
  void Disable(GLenum cap) override { enable(cap, false); }

#define FFL_SHADOWED(method, name, F, params, args)                                     \
  void method params override {                                                           \
    both([&] { ctx_.method args; }, compat_, [&] { FFL_ALSO(name, F, FFL_UNPAREN args); }); \
  }
#define FFL_UNPAREN(...) __VA_ARGS__
  FFL_SHADOWED(Lightf, "glLightf", void (*)(GLenum, GLenum, GLfloat), (GLenum l, GLenum p, GLfloat v), (l, p, v))
  FFL_SHADOWED(Lighti, "glLighti", void (*)(GLenum, GLenum, GLint), (GLenum l, GLenum p, GLint v), (l, p, v))
  FFL_SHADOWED(Lightfv, "glLightfv", void (*)(GLenum, GLenum, const GLfloat*), (GLenum l, GLenum p, const GLfloat* v), (l, p, v))
  FFL_SHADOWED(Lightiv, "glLightiv", void (*)(GLenum, GLenum, const GLint*), (GLenum l, GLenum p, const GLint* v), (l, p, v))
  FFL_SHADOWED(Materialf, "glMaterialf", void (*)(GLenum, GLenum, GLfloat), (GLenum f, GLenum p, GLfloat v), (f, p, v))
  FFL_SHADOWED(Materiali, "glMateriali", void (*)(GLenum, GLenum, GLint), (GLenum f, GLenum p, GLint v), (f, p, v))
  FFL_SHADOWED(Materialfv, "glMaterialfv", void (*)(GLenum, GLenum, const GLfloat*), (GLenum f, GLenum p, const GLfloat* v), (f, p, v))
  FFL_SHADOWED(Materialiv, "glMaterialiv", void (*)(GLenum, GLenum, const GLint*), (GLenum f, GLenum p, const GLint* v), (f, p, v))
  FFL_SHADOWED(LightModelf, "glLightModelf", void (*)(GLenum, GLfloat), (GLenum p, GLfloat v), (p, v))
  FFL_SHADOWED(LightModeli, "glLightModeli", void (*)(GLenum, GLint), (GLenum p, GLint v), (p, v))
  FFL_SHADOWED(LightModelfv, "glLightModelfv", void (*)(GLenum, const GLfloat*), (GLenum p, const GLfloat* v), (p, v))
  FFL_SHADOWED(LightModeliv, "glLightModeliv", void (*)(GLenum, const GLint*), (GLenum p, const GLint* v), (p, v))
  FFL_SHADOWED(ColorMaterial, "glColorMaterial", void (*)(GLenum, GLenum), (GLenum f, GLenum m), (f, m))
  FFL_SHADOWED(ShadeModel, "glShadeModel", void (*)(GLenum), (GLenum m), (m))
  FFL_SHADOWED(MatrixMode, "glMatrixMode", void (*)(GLenum), (GLenum m), (m))
  FFL_SHADOWED(LoadIdentity, "glLoadIdentity", void (*)(), (), ())
  FFL_SHADOWED(LoadMatrixf, "glLoadMatrixf", void (*)(const GLfloat*), (const GLfloat* m), (m))
  FFL_SHADOWED(LoadMatrixd, "glLoadMatrixd", void (*)(const GLdouble*), (const GLdouble* m), (m))
  FFL_SHADOWED(MultMatrixf, "glMultMatrixf", void (*)(const GLfloat*), (const GLfloat* m), (m))
  FFL_SHADOWED(MultMatrixd, "glMultMatrixd", void (*)(const GLdouble*), (const GLdouble* m), (m))
  FFL_SHADOWED(PushMatrix, "glPushMatrix", void (*)(), (), ())
  FFL_SHADOWED(PopMatrix, "glPopMatrix", void (*)(), (), ())
  FFL_SHADOWED(Translatef, "glTranslatef", void (*)(GLfloat, GLfloat, GLfloat), (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
  FFL_SHADOWED(Rotatef, "glRotatef", void (*)(GLfloat, GLfloat, GLfloat, GLfloat), (GLfloat a, GLfloat x, GLfloat y, GLfloat z), (a, x, y, z))
  FFL_SHADOWED(Scalef, "glScalef", void (*)(GLfloat, GLfloat, GLfloat), (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
  FFL_SHADOWED(Frustum, "glFrustum", void (*)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble),
               (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f), (l, r, b, t, n, f))
  FFL_SHADOWED(Ortho, "glOrtho", void (*)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble),
               (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f), (l, r, b, t, n, f))
  FFL_SHADOWED(Normal3f, "glNormal3f", void (*)(GLfloat, GLfloat, GLfloat), (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
  FFL_SHADOWED(Color4f, "glColor4f", void (*)(GLfloat, GLfloat, GLfloat, GLfloat), (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a))
  FFL_SHADOWED(TexCoord4f, "glTexCoord4f", void (*)(GLfloat, GLfloat, GLfloat, GLfloat), (GLfloat s, GLfloat t, GLfloat r, GLfloat q), (s, t, r, q))
#undef FFL_SHADOWED

  // Raster state: every profile's driver keeps it.
#define FFL_RASTER(method, name, F, params, args)                                      \
  void method params override {                                                          \
    both([&] { ctx_.method args; }, true, [&] { FFL_ALSO(name, F, FFL_UNPAREN args); }); \
  }
  FFL_RASTER(FrontFace, "glFrontFace", void (*)(GLenum), (GLenum m), (m))
  FFL_RASTER(Viewport, "glViewport", void (*)(GLint, GLint, GLsizei, GLsizei), (GLint x, GLint y, GLsizei w, GLsizei h), (x, y, w, h))
  FFL_RASTER(DepthFunc, "glDepthFunc", void (*)(GLenum), (GLenum f), (f))
  FFL_RASTER(DepthMask, "glDepthMask", void (*)(GLboolean), (GLboolean f), (f))
  FFL_RASTER(CullFace, "glCullFace", void (*)(GLenum), (GLenum m), (m))
  FFL_RASTER(Scissor, "glScissor", void (*)(GLint, GLint, GLsizei, GLsizei), (GLint x, GLint y, GLsizei w, GLsizei h), (x, y, w, h))
  FFL_RASTER(LineWidth, "glLineWidth", void (*)(GLfloat), (GLfloat w), (w))
  FFL_RASTER(PolygonOffset, "glPolygonOffset", void (*)(GLfloat, GLfloat), (GLfloat f, GLfloat u), (f, u))
  FFL_RASTER(ClearColor, "glClearColor", void (*)(GLfloat, GLfloat, GLfloat, GLfloat), (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a))
  FFL_RASTER(Clear, "glClear", void (*)(GLbitfield), (GLbitfield m), (m))
#undef FFL_RASTER
#undef FFL_UNPAREN
  void PolygonMode(GLenum face, GLenum mode) override {
    both([&] { ctx_.PolygonMode(face, mode); }, !es_, [&] { FFL_ALSO("glPolygonMode", void (*)(GLenum, GLenum), compat_ ? face : GLenum(GL_FRONT_AND_BACK), mode); });
  }
  void PointSize(GLfloat size) override {
    both([&] { ctx_.PointSize(size); }, !es_, [&] { FFL_ALSO("glPointSize", void (*)(GLfloat), size); });
  }
  void ClearDepth(GLdouble depth) override {
    both([&] { ctx_.ClearDepth(depth); }, true, [&] {
      if (es_) FFL_ALSO("glClearDepthf", void (*)(GLfloat), static_cast<GLfloat>(depth));
      else FFL_ALSO("glClearDepth", void (*)(GLdouble), depth);
    });
  }

  void PushAttrib(GLbitfield mask) override {
    const float depth = attrib_depth();
    both([&] { ctx_.PushAttrib(mask); }, compat_, [&] { FFL_ALSO("glPushAttrib", void (*)(GLbitfield), mask); });
    if (attrib_depth() > depth) owner_.pushed_env_modes.emplace_back(mask, owner_.texture_env_mode0);
  }
  // A core or ES driver has no attribute stack: the raster state ffl popped is set again.
  void PopAttrib() override {
    const float depth = attrib_depth();
    owner_.fixed_function_changed();
    both([&] { ctx_.PopAttrib(); }, true, [&] {
      if (compat_) {
        FFL_ALSO("glPopAttrib", void (*)());
        owner_.reread_other_texcoords();
      } else {
        sync_raster();
      }
    });
    if (attrib_depth() < depth && !owner_.pushed_env_modes.empty()) {
      const auto [mask, mode] = owner_.pushed_env_modes.back();
      owner_.pushed_env_modes.pop_back();
      if (mask & GL_TEXTURE_BIT) owner_.texture_env_mode0 = mode;
    }
  }

  // A primitive the driver draws itself (LiveContext::driver_draws) gets its vertices, each
  // as it comes, after the current attributes shadowed to it.
  void Begin(GLenum mode) override {
    const bool driver_draws = owner_.driver_draws(ctx_) && !ctx_.inside_begin_end();
    ctx_.Begin(mode);
    passing_through_ = driver_draws && ctx_.inside_begin_end();
    if (passing_through_) FFL_ALSO("glBegin", void (*)(GLenum), mode);
  }
  void End() override {
    const bool was = passing_through_;
    ctx_.End();
    if (was) FFL_ALSO("glEnd", void (*)());
    passing_through_ = false;
  }
  void Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) override {
    ctx_.Vertex4f(x, y, z, w);
    if (passing_through_) FFL_ALSO("glVertex4f", void (*)(GLfloat, GLfloat, GLfloat, GLfloat), x, y, z, w);
  }
  void IndexedVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w, std::uint32_t element) override {
    ctx_.IndexedVertex4f(x, y, z, w, element);
    if (passing_through_) FFL_ALSO("glVertex4f", void (*)(GLfloat, GLfloat, GLfloat, GLfloat), x, y, z, w);
  }

  // Evaluators and queries are ffl's alone: it emits the evaluated vertices itself.
  void Map1f(GLenum t, GLfloat u1, GLfloat u2, GLint s, GLint o, const GLfloat* p) override { ctx_.Map1f(t, u1, u2, s, o, p); }
  void Map2f(GLenum t, GLfloat u1, GLfloat u2, GLint us, GLint uo, GLfloat v1, GLfloat v2, GLint vs, GLint vo,
             const GLfloat* p) override {
    ctx_.Map2f(t, u1, u2, us, uo, v1, v2, vs, vo, p);
  }
  void MapGrid1f(GLint n, GLfloat u1, GLfloat u2) override { ctx_.MapGrid1f(n, u1, u2); }
  void MapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) override { ctx_.MapGrid2f(un, u1, u2, vn, v1, v2); }
  // Inside a primitive the driver draws, an evaluated vertex goes to it as ffl evaluates it
  // (forward_evaluated): the driver has no maps of its own.
  void EvalCoord1f(GLfloat u) override { evaluate([&] { ctx_.EvalCoord1f(u); }); }
  void EvalCoord2f(GLfloat u, GLfloat v) override { evaluate([&] { ctx_.EvalCoord2f(u, v); }); }
  void EvalPoint1(GLint i) override { evaluate([&] { ctx_.EvalPoint1(i); }); }
  void EvalPoint2(GLint i, GLint j) override { evaluate([&] { ctx_.EvalPoint2(i, j); }); }
  bool forwarding_evaluated() const { return forwarding_evaluated_; }
  // The evaluated vertex `p` to the driver, with the normal and colour it was evaluated with
  // (ffl's current ones while it evaluates).
  void forward_evaluated(const glm::vec4& p) {
    send_current_normal_and_color();
    FFL_ALSO("glVertex4f", void (*)(GLfloat, GLfloat, GLfloat, GLfloat), p.x, p.y, p.z, p.w);
  }
  void EvalMesh1(GLenum m, GLint i1, GLint i2) override { ctx_.EvalMesh1(m, i1, i2); }
  void EvalMesh2(GLenum m, GLint i1, GLint i2, GLint j1, GLint j2) override { ctx_.EvalMesh2(m, i1, i2, j1, j2); }
  GLenum GetError() override { return ctx_.GetError(); }
  void GetFloatv(GLenum pname, GLfloat* params) override { ctx_.GetFloatv(pname, params); }

 private:
  // A texture target's enable belongs to the active unit: ffl keeps unit 0's, and a
  // compatibility driver every unit's; a core or ES driver has none.
  void enable(GLenum cap, bool on) {
    if (LiveContext::fixed_function_enable(cap)) owner_.fixed_function_changed();
    auto driver = [&] {
      if (on) FFL_ALSO("glEnable", void (*)(GLenum), cap);
      else FFL_ALSO("glDisable", void (*)(GLenum), cap);
    };
    if (texture_target(cap) && owner_.active_texture != 0) {
      if (compat_) driver();
      return;
    }
    both([&] { on ? ctx_.Enable(cap) : ctx_.Disable(cap); }, compat_ || core_capability(cap), driver);
  }

  template <class Call, class Also>
  void both(Call call, bool pass_on, Also also) {
    const std::uint64_t errors = ctx_.errors_recorded();
    call();
    if (pass_on && ctx_.errors_recorded() == errors) also();
  }

  void sync_raster() {
    const RasterState& r = ctx_.raster();
    auto set = [&](GLenum cap, bool on) {
      if (on) FFL_ALSO("glEnable", void (*)(GLenum), cap);
      else FFL_ALSO("glDisable", void (*)(GLenum), cap);
    };
    set(GL_DEPTH_TEST, r.depth_test);
    set(GL_CULL_FACE, r.cull_face);
    set(GL_SCISSOR_TEST, r.scissor_test);
    set(GL_POLYGON_OFFSET_FILL, r.offset_fill);
    FFL_ALSO("glDepthFunc", void (*)(GLenum), r.depth_func);
    FFL_ALSO("glDepthMask", void (*)(GLboolean), GLboolean(r.depth_mask));
    FFL_ALSO("glCullFace", void (*)(GLenum), r.cull_face_mode);
    FFL_ALSO("glFrontFace", void (*)(GLenum), ctx_.state().front_face);
    FFL_ALSO("glPolygonOffset", void (*)(GLfloat, GLfloat), r.offset_factor, r.offset_units);
    if (r.scissor[2] > 0 || r.scissor[3] > 0) FFL_ALSO("glScissor", void (*)(GLint, GLint, GLsizei, GLsizei), r.scissor[0], r.scissor[1], r.scissor[2], r.scissor[3]);
    if (r.viewport[2] > 0 || r.viewport[3] > 0) FFL_ALSO("glViewport", void (*)(GLint, GLint, GLsizei, GLsizei), r.viewport[0], r.viewport[1], r.viewport[2], r.viewport[3]);
  }

  // An evaluation, and where the driver draws, the current normal and colour put back in it
  // after (evaluation leaves them as they were, GL 2.1 section 5.1).
  template <class Evaluation>
  void evaluate(Evaluation evaluation) {
    forwarding_evaluated_ = passing_through_;
    evaluation();
    forwarding_evaluated_ = false;
    if (passing_through_) send_current_normal_and_color();
  }
  void send_current_normal_and_color() {
    const glm::vec3& n = ctx_.current_normal();
    const glm::vec4& c = ctx_.current_color();
    FFL_ALSO("glNormal3f", void (*)(GLfloat, GLfloat, GLfloat), n.x, n.y, n.z);
    FFL_ALSO("glColor4f", void (*)(GLfloat, GLfloat, GLfloat, GLfloat), c.r, c.g, c.b, c.a);
  }

  float attrib_depth() {
    float depth = 0;
    ctx_.GetFloatv(GL_ATTRIB_STACK_DEPTH, &depth);
    return depth;
  }

  Context& ctx_;
  bool compat_, es_;
  LiveContext& owner_;
  bool passing_through_ = false;
  bool forwarding_evaluated_ = false;
};

LiveContext::LiveContext(Profile profile) : profile_(profile), drawer_(std::make_unique<LiveDrawer>(profile, live_mode())) {
  CapiFrontEnd front_end;
  front_end.wrap = [this](Context& ctx) {
    auto api = std::make_unique<LiveApi>(ctx, profile_, *this);
    api_ = api.get();
    return api;
  };
  front_end.listener = this;
  capi_ = create_capi_context(kDefaultMaxLights, std::move(front_end));
  // The CPU path lights on the CPU under each draw's state, so it keeps nothing; core and ES
  // contexts split quads and polygons by what the clipper will do, which a draw's matrices decide.
  if (profile_ == Profile::Compatibility && live_mode() != LiveMode::Cpu) capi_lists(capi_).set_primitive_handler(this);
}

LiveContext::~LiveContext() { fflDestroyContext(capi_); }

Context& LiveContext::context() { return capi_context(capi_); }

std::uint64_t LiveContext::errors_recorded() { return context().errors_recorded() + capi_lists(capi_).errors_recorded(); }

void LiveContext::note_errors(std::uint64_t before) {
  if (ffl_error_pending_ || errors_recorded() == before) return;
  ffl_error_pending_ = true;
  static const auto driver_get_error = reinterpret_cast<GLenum (*)()>(real_symbol("glGetError"));
  if (driver_get_error && earlier_driver_error_ == GL_NO_ERROR) earlier_driver_error_ = driver_get_error();
}

GLenum LiveContext::take_earlier_driver_error() {
  const GLenum e = earlier_driver_error_;
  earlier_driver_error_ = GL_NO_ERROR;
  return e;
}

bool LiveContext::driver_draws(const Context& ctx) const {
  return profile_ == Profile::Compatibility && (app_program != 0 || !ctx.state().lighting);
}

bool LiveContext::arrays_need_driver() const {
  return app_program != 0 || array_in_buffer[0] || array_in_buffer[1] || array_in_buffer[2] || array_in_buffer[3];
}

bool LiveContext::fixed_function_enable(GLenum cap) {
  return cap == GL_FOG || cap == GL_ALPHA_TEST || (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + 8) || texture_target(cap) ||
         (cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q);
}

namespace {

TexGen tex_gen_of(GLint mode) {
  switch (mode) {
    case GL_OBJECT_LINEAR: return TexGen::ObjectLinear;
    case GL_EYE_LINEAR: return TexGen::EyeLinear;
    case GL_SPHERE_MAP: return TexGen::SphereMap;
    case GL_REFLECTION_MAP: return TexGen::ReflectionMap;
    case GL_NORMAL_MAP: return TexGen::NormalMap;
    default: return TexGen::Off;
  }
}

FogMode fog_mode_of(GLint mode) {
  switch (mode) {
    case GL_EXP: return FogMode::Exp;
    case GL_EXP2: return FogMode::Exp2;
    default: return FogMode::Linear;
  }
}

}  // namespace

// Queries that are valid in any compatibility context, so that none sets the driver's error.
const DriverFixedFunction& LiveContext::fixed_function() {
  if (fixed_function_known_) return fixed_function_;
  const Driver& d = driver();
  GlslOptions::FixedFragmentReads r;
  GLint units = 1, planes = 6;
  d.GetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  d.GetIntegerv(GL_MAX_CLIP_PLANES, &planes);
  r.texture_units = 0;
  for (GLint u = 0; u < std::min<GLint>(units, 4); ++u) {
    d.ActiveTexture(GL_TEXTURE0 + u);
    for (GLenum target : {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP})
      if (d.IsEnabled(target)) r.texture_units |= std::uint8_t(1u << u);
    // The unit's coordinate generation, which the vertex stage ffl supplies must do itself.
    if (!(r.texture_units & (1u << u)) || !d.GetTexGeniv) continue;
    for (GLenum c = 0; c < 4; ++c) {
      if (!d.IsEnabled(GL_TEXTURE_GEN_S + c)) continue;
      GLint mode = 0;
      d.GetTexGeniv(GL_S + c, GL_TEXTURE_GEN_MODE, &mode);
      r.texture_generation[u][c] = tex_gen_of(mode);
    }
  }
  d.ActiveTexture(GL_TEXTURE0 + active_texture);
  r.fog = d.IsEnabled(GL_FOG);
  r.clip_vertex = false;
  for (GLint p = 0; p < planes; ++p) r.clip_vertex = r.clip_vertex || d.IsEnabled(GL_CLIP_PLANE0 + p);
  // The fixed fragment stage's fog and alpha test, for ffl's fragment shader per fragment.
  GlslOptions::FixedFragmentStage stage;
  if (r.fog) {
    GLint mode = GL_EXP;
    d.GetIntegerv(GL_FOG_MODE, &mode);
    stage.fog = fog_mode_of(mode);
  }
  if (d.IsEnabled(GL_ALPHA_TEST)) {
    GLint func = GL_ALWAYS;
    d.GetIntegerv(GL_ALPHA_TEST_FUNC, &func);
    if (func >= GL_NEVER && func <= GL_ALWAYS) stage.alpha_func = static_cast<AlphaFunc>(func - GL_NEVER);
    d.GetFloatv(GL_ALPHA_TEST_REF, &stage.alpha_ref);
  }
  fixed_function_ = {r, stage};
  fixed_function_known_ = true;
  return fixed_function_;
}

void LiveContext::on_begin(const Context& ctx, GLenum mode) { recorder_.on_begin(ctx, mode); }
void LiveContext::on_vertex(const Context& ctx, const glm::vec4& p) {
  if (api_->forwarding_evaluated()) api_->forward_evaluated(p);
  recorder_.on_vertex(ctx, p);
  if (other_texcoords_used_) captured_other_texcoords_.push_back(other_texcoords_);
}

void LiveContext::reread_other_texcoords() {
  if (!other_texcoords_used_) return;
  const Driver& d = driver();
  for (GLenum unit = 1; unit <= 3; ++unit) {
    d.ActiveTexture(GL_TEXTURE0 + unit);
    d.GetFloatv(GL_CURRENT_TEXTURE_COORDS, &other_texcoords_[unit - 1].x);
  }
  d.ActiveTexture(GL_TEXTURE0 + active_texture);
}

void LiveContext::set_other_texcoord(GLenum unit, const glm::vec4& coord) {
  if (unit < 1 || unit > 3) return;
  // From the first call on, every captured vertex carries the three; those before it had the
  // initial (0, 0, 0, 1).
  if (!other_texcoords_used_) captured_other_texcoords_.assign(capture_.vertices.size(), other_texcoords_);
  other_texcoords_used_ = true;
  other_texcoords_[unit - 1] = coord;
}
void LiveContext::on_end(const Context&) {
  if (api_->passing_through()) {
    ++(app_program != 0 ? stats().driver_draws : stats().unlit_driver_draws);
  } else if (!capture_.primitives.empty() && capture_.primitives.back().count > 0) {
    static const DriverFixedFunction kNone;
    const bool other = other_texcoords_used_ && captured_other_texcoords_.size() == capture_.vertices.size();
    drawer_->draw(capture_, capture_.primitives.back(), texture_unit0(), profile_ == Profile::Compatibility ? fixed_function() : kNone,
                  keeping_ ? &*keeping_ : nullptr, other ? &captured_other_texcoords_ : nullptr);
  }
  keeping_.reset();
  captured_other_texcoords_.clear();
  capture_.vertices.clear();
  capture_.primitives.clear();
  // The state snapshots are kept while few, so that an unchanged state is not copied again.
  if (capture_.states.size() > 64) capture_.states.clear();
}

namespace {

// The base internal format (GL 2.1 table 3.15) of an internal format as glTexImage2D takes it:
// the components of GL 1.0 (1 to 4), the base and sized formats. Others (floating-point,
// compressed, depth) count as RGBA.
TextureBase texture_base_of(GLint format) {
  switch (format) {
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
    case GL_SLUMINANCE: case GL_SLUMINANCE8:
      return TextureBase::Luminance;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16: case GL_SLUMINANCE_ALPHA:
    case GL_SLUMINANCE8_ALPHA8:
      return TextureBase::LuminanceAlpha;
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16:
      return TextureBase::Alpha;
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
      return TextureBase::Intensity;
    case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGB12:
    case GL_RGB16: case GL_RGB565: case GL_SRGB: case GL_SRGB8: case GL_RGB16F: case GL_RGB32F: case GL_R11F_G11F_B10F:
    case GL_RGB9_E5: case GL_RED: case GL_R8: case GL_RG: case GL_RG8:
      return TextureBase::Rgb;
    default:
      return TextureBase::Rgba;
  }
}

}  // namespace

TextureUnit0 LiveContext::texture_unit0() {
  Context& ctx = context();
  TextureUnit0 unit{ctx.IsEnabled(GL_TEXTURE_2D) == GL_TRUE, texture_env_mode0, ctx.texture_matrix()};
  // Where ffl's fragment shader textures (a core or ES context, or per fragment), the bound
  // texture's format decides the environment's result: asked of the driver at each such draw.
  const bool ffl_textures = profile_ != Profile::Compatibility || live_mode() == LiveMode::PerFragment;
  const Driver& d = driver();
  if (unit.enabled && ffl_textures && d.GetTexLevelParameteriv) {
    if (active_texture != 0) d.ActiveTexture(GL_TEXTURE0);
    GLint format = GL_RGBA;
    d.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    if (active_texture != 0) d.ActiveTexture(GL_TEXTURE0 + active_texture);
    unit.base = texture_base_of(format);
  }
  return unit;
}

bool LiveContext::draw_kept(const ListPrimitive& p) {
  keeping_.reset();
  // A primitive the driver draws runs its calls (LiveApi::Begin).
  Context& ctx = context();
  if (driver_draws(ctx) || ctx.inside_begin_end()) return false;
  if (drawer_->draw_kept(p, ctx, texture_unit0(), fixed_function())) return true;
  keeping_ = p;
  return false;
}

bool LiveContext::draw_kept_run(std::span<const ListPrimitive> members) {
  keeping_.reset();
  Context& ctx = context();
  if (driver_draws(ctx) || ctx.inside_begin_end()) return false;
  return drawer_->draw_kept_run(members, ctx, texture_unit0(), fixed_function(), first_vertex_convention);
}

void LiveContext::forget(std::uint64_t list) { drawer_->forget(list); }

namespace {

struct Registry {
  std::mutex mutex;
  std::unordered_map<const void*, std::unique_ptr<LiveContext>> contexts;
};
Registry& registry() {
  static Registry* r = new Registry;  // never destroyed: contexts may outlive static destruction
  return *r;
}
thread_local LiveContext* t_current = nullptr;

Profile profile_of_current() {
  const Driver& d = driver();
  const char* version = d.GetString ? reinterpret_cast<const char*>(d.GetString(GL_VERSION)) : nullptr;
  if (version && std::strncmp(version, "OpenGL ES", 9) == 0) return Profile::Es;
  GLint mask = 0;
  if (d.GetIntegerv) {
    d.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    if (d.GetError) (void)d.GetError();  // a GL 2.1 driver has no profile mask
  }
  return (mask & GL_CONTEXT_CORE_PROFILE_BIT) ? Profile::Core : Profile::Compatibility;
}

}  // namespace

LiveContext* current() { return t_current; }

void make_current(const void* handle) {
  if (live_mode() == LiveMode::Off || !handle) {
    t_current = nullptr;
    fflMakeCurrent(nullptr);
    return;
  }
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::unique_ptr<LiveContext>& c = r.contexts[handle];
  if (!c) c = std::make_unique<LiveContext>(profile_of_current());
  t_current = c.get();
  fflMakeCurrent(c->capi());
}

void forget_context(const void* handle) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  auto it = r.contexts.find(handle);
  if (it == r.contexts.end()) return;
  if (t_current == it->second.get()) {
    t_current = nullptr;
    fflMakeCurrent(nullptr);
  }
  r.contexts.erase(it);
}

}  // namespace ffl::live

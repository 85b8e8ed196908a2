// Script stage: replays parsed calls into a GlApi (DESIGN.md section 4). Variants are folded
// into the GlApi's core calls exactly as GL converts them (GL 2.1 table 2.9 for integer
// normals and colours); GLU and GLUT helpers expand into matrices and immediate-mode geometry.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "ffl/display_lists.h"
#include "ffl/evaluators.h"
#include "ffl/glu.h"
#include "ffl/script.h"

namespace ffl {
namespace {

struct CallError {
  SourceLocation where;
  std::string message;
};

// Reads one call's arguments, failing with a located message.
class Args {
 public:
  explicit Args(const ScriptCall& call) : call_(call) {}

  std::optional<CallError> expect_count(size_t n) const {
    if (call_.args.size() == n) return std::nullopt;
    return CallError{call_.where, call_.name + " takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
                                      ", got " + std::to_string(call_.args.size())};
  }

  // A scalar argument; an array here is an error.
  std::optional<CallError> scalar(size_t i, double& out) const {
    const ScriptArg& a = call_.args[i];
    if (a.is_array || a.values.size() != 1)
      return CallError{a.where, "argument " + std::to_string(i + 1) + " of " + call_.name + " must be a single value"};
    out = a.values[0];
    return std::nullopt;
  }

  // An array argument of at least `min_count` values.
  std::optional<CallError> array(size_t i, size_t min_count, std::vector<double>& out) const {
    const ScriptArg& a = call_.args[i];
    if (!a.is_array)
      return CallError{a.where, "argument " + std::to_string(i + 1) + " of " + call_.name + " must be an array {...}"};
    if (a.values.size() < min_count)
      return CallError{a.where, call_.name + " reads " + std::to_string(min_count) + " values here, the array has " +
                                    std::to_string(a.values.size())};
    out = a.values;
    return std::nullopt;
  }

 private:
  const ScriptCall& call_;
};

// Every handler issues into the display-list layer, so that any call can be compiled into a list.
using Handler = std::function<std::optional<CallError>(const ScriptCall&, DisplayListApi&)>;

GLenum as_enum(double v) {
  return v >= 0 && v <= std::numeric_limits<GLenum>::max() ? static_cast<GLenum>(v) : 0xFFFFFFFFu;
}
GLint as_int(double v) {
  if (std::isnan(v)) return 0;
  return static_cast<GLint>(std::clamp(v, -2147483648.0, 2147483647.0));
}

// An unknown pname reads one value: GL rejects it, and the script still has to say it.
int light_values(GLenum pname) { return std::max(1, light_param_count(pname)); }
int material_values(GLenum pname) { return std::max(1, material_param_count(pname)); }
int light_model_values(GLenum pname) { return std::max(1, light_model_param_count(pname)); }

// Vector parameter calls (glLightfv, glMaterialiv, glLightModelfv...): `lead` enum arguments,
// the last of them the pname, then an array at least as long as that pname reads.
template <class F>
Handler vector_parameter(int lead, int (*count_of)(GLenum), F f) {
  return [=](const ScriptCall& call, DisplayListApi& api) -> std::optional<CallError> {
    Args a(call);
    if (auto e = a.expect_count(lead + 1)) return e;
    std::array<double, 2> idx{};
    for (int i = 0; i < lead; ++i)
      if (auto e = a.scalar(i, idx[i])) return e;
    std::vector<double> values;
    if (auto e = a.array(lead, count_of(as_enum(idx[lead - 1])), values)) return e;
    values.resize(std::max<size_t>(values.size(), 4), 0.0);  // GL never reads past 4 here
    f(api, idx, values);
    return std::nullopt;
  };
}

std::vector<float> to_floats(const std::vector<double>& v) { return {v.begin(), v.end()}; }
std::vector<GLint> to_ints(const std::vector<double>& v) {
  std::vector<GLint> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = as_int(v[i]);
  return out;
}

// Calls taking N scalars, converted to double.
template <size_t N, class F>
Handler scalars(F f) {
  return [=](const ScriptCall& call, DisplayListApi& api) -> std::optional<CallError> {
    Args a(call);
    if (auto e = a.expect_count(N)) return e;
    std::array<double, N> v{};
    for (size_t i = 0; i < N; ++i)
      if (auto e = a.scalar(i, v[i])) return e;
    f(api, v);
    return std::nullopt;
  };
}

// GLUT solids with two tessellation counts starting at argument `first`: each must lie in
// [0, kMaxTessellation], so that one call cannot ask for billions of vertices.
constexpr double kMaxTessellation = 4096;

template <size_t N, class F>
Handler tessellated(size_t first, F f) {
  const Handler inner = scalars<N>(f);
  return [=](const ScriptCall& call, DisplayListApi& api) -> std::optional<CallError> {
    Args a(call);
    if (auto e = a.expect_count(N)) return e;
    for (size_t i = first; i < first + 2; ++i) {
      double v = 0;
      if (auto e = a.scalar(i, v)) return e;
      if (!(v >= 0 && v <= kMaxTessellation))
        return CallError{call.args[i].where, call.name + ": argument " + std::to_string(i + 1) +
                                                 " must be a tessellation count in [0, 4096]"};
    }
    return inner(call, api);
  };
}

// Vector forms (glVertex3fv, glColor4ubv...): one array of N values, handed on as scalars.
template <size_t N, class F>
Handler vector_of(F f) {
  return [=](const ScriptCall& call, DisplayListApi& api) -> std::optional<CallError> {
    Args a(call);
    if (auto e = a.expect_count(1)) return e;
    std::vector<double> values;
    if (auto e = a.array(0, N, values)) return e;
    std::array<double, N> v{};
    std::copy_n(values.begin(), N, v.begin());
    f(api, v);
    return std::nullopt;
  };
}

float f32(double v) { return static_cast<float>(v); }

// glMap1/glMap2 (f or d: values are converted to float either way): the scalars, then the
// control points, an array at least as long as the layout reads. An order or stride GL rejects
// reads nothing: the call goes on with no points and GL's error.
Handler map_call(int dimensions) {
  return [=](const ScriptCall& call, DisplayListApi& api) -> std::optional<CallError> {
    Args a(call);
    const size_t scalars = dimensions == 1 ? 5 : 9;
    if (auto e = a.expect_count(scalars + 1)) return e;
    std::array<double, 9> v{};
    for (size_t i = 0; i < scalars; ++i)
      if (auto e = a.scalar(i, v[i])) return e;
    const GLenum target = as_enum(v[0]);
    const GLint ustride = as_int(v[3]), uorder = as_int(v[4]);
    const GLint vstride = dimensions == 1 ? 0 : as_int(v[7]), vorder = dimensions == 1 ? 1 : as_int(v[8]);
    const bool valid = Evaluators::layout_ok(target, dimensions, ustride, uorder, vstride, vorder) > 0 &&
                       ustride <= (1 << 20) && vstride <= (1 << 20);
    std::vector<double> points;
    if (auto e = a.array(scalars, valid ? Evaluators::floats_read(target, ustride, uorder, vstride, vorder) : 0, points))
      return e;
    const std::vector<float> f = to_floats(points);
    const float* data = valid ? f.data() : nullptr;
    if (dimensions == 1) api.Map1f(target, f32(v[1]), f32(v[2]), ustride, uorder, data);
    else api.Map2f(target, f32(v[1]), f32(v[2]), ustride, uorder, f32(v[5]), f32(v[6]), vstride, vorder, data);
    return std::nullopt;
  };
}

// A 4x4 matrix argument (column-major as GL; `transpose` for the *TransposeMatrix calls).
template <class F>
Handler matrix_call(bool transpose, F f) {
  return [=](const ScriptCall& call, DisplayListApi& api) -> std::optional<CallError> {
    Args a(call);
    if (auto e = a.expect_count(1)) return e;
    std::vector<double> m;
    if (auto e = a.array(0, 16, m)) return e;
    m.resize(16);
    if (transpose)
      for (int r = 0; r < 4; ++r)
        for (int c = r + 1; c < 4; ++c) std::swap(m[r * 4 + c], m[c * 4 + r]);
    f(api, m.data());
    return std::nullopt;
  };
}

using A1 = std::array<double, 1>;
using A2 = std::array<double, 2>;
using A3 = std::array<double, 3>;
using A4 = std::array<double, 4>;
using A6 = std::array<double, 6>;
using A9 = std::array<double, 9>;


void vertex(GlApi& api, double x, double y, double z, double w) { api.Vertex4f(f32(x), f32(y), f32(z), f32(w)); }

void glu_perspective_call(GlApi& api, const A4& v) { glu_perspective(api, v[0], v[1], v[2], v[3]); }
void glu_look_at_call(GlApi& api, const A9& v) { glu_look_at(api, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]); }

// ---------------------------------------------------------------- vertex arrays

// A pointer argument's bytes: a blob as it is, or a {...} array packed as `type` (as a C array
// of that type would be); none for NULL or a buffer offset, which scripts do not model.
VertexArrays::Bytes pointer_bytes(const ScriptArg& arg, GLenum type) {
  if (!arg.is_array) return nullptr;
  auto bytes = std::make_shared<std::vector<unsigned char>>();
  if (arg.is_blob) {
    bytes->assign(arg.values.begin(), arg.values.end());
    return bytes;
  }
  auto put = [&]<class T>(T v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes->insert(bytes->end(), p, p + sizeof v);
  };
  for (double v : arg.values) {
    const double c = std::isnan(v) ? 0.0 : std::clamp(v, -2147483648.0, 4294967295.0);
    switch (type) {
      case gl::BYTE: put(static_cast<std::int8_t>(static_cast<std::int64_t>(c))); break;
      case gl::UNSIGNED_BYTE: put(static_cast<std::uint8_t>(static_cast<std::int64_t>(c))); break;
      case gl::SHORT: put(static_cast<std::int16_t>(static_cast<std::int64_t>(c))); break;
      case gl::UNSIGNED_SHORT: put(static_cast<std::uint16_t>(static_cast<std::int64_t>(c))); break;
      case gl::INT: put(static_cast<std::int32_t>(static_cast<std::int64_t>(c))); break;
      case gl::UNSIGNED_INT: put(static_cast<std::uint32_t>(static_cast<std::int64_t>(c))); break;
      case 0x140A /* GL_DOUBLE */: put(v); break;
      default: put(static_cast<float>(v)); break;  // GL_FLOAT, and a type GL will reject
    }
  }
  return bytes;
}

// glCallLists(n, type, {names}): the array holds n names of `type`, or for GL_2_BYTES,
// GL_3_BYTES and GL_4_BYTES n groups of that many bytes (a blob: the raw bytes), packed as GL
// would read them.
std::optional<CallError> call_lists(const ScriptCall& call, DisplayListApi& gl) {
  Args a(call);
  if (auto e = a.expect_count(3)) return e;
  double n = 0, type_value = 0;
  if (auto e = a.scalar(0, n)) return e;
  if (auto e = a.scalar(1, type_value)) return e;
  const GLenum type = as_enum(type_value);
  const GLsizei count = as_int(n);
  const bool grouped = type >= gl::TWO_BYTES && type <= gl::FOUR_BYTES;
  size_t values_per_name = grouped ? 2 + (type - gl::TWO_BYTES) : 1;
  if (call.args[2].is_blob) {  // a blob's values are bytes: a wider name takes several
    if (type == gl::SHORT || type == gl::UNSIGNED_SHORT) values_per_name = 2;
    if (type == gl::INT || type == gl::UNSIGNED_INT || type == gl::FLOAT) values_per_name = 4;
  }
  std::vector<double> values;
  if (auto e = a.array(2, static_cast<size_t>(std::max(count, 0)) * values_per_name, values)) return e;
  const VertexArrays::Bytes packed = pointer_bytes(call.args[2], grouped ? gl::UNSIGNED_BYTE : type);
  gl.CallLists(count, type, packed->data());
  return std::nullopt;
}

// A draw's message (a read past a script's bytes) as a located error.
std::optional<CallError> draw_error(const ScriptCall& call, const std::string& message) {
  if (message.empty()) return std::nullopt;
  return CallError{call.where, call.name + " " + message};
}

// Pointer calls: `lead` scalar arguments, then the pointer; `type_at` is the type's index.
template <size_t N, class F>
Handler pointer_call(size_t type_at, F f) {
  return [=](const ScriptCall& call, DisplayListApi& gl) -> std::optional<CallError> {
    Args a(call);
    if (auto e = a.expect_count(N + 1)) return e;
    std::array<double, N> v{};
    for (size_t i = 0; i < N; ++i)
      if (auto e = a.scalar(i, v[i])) return e;
    VertexArrays::Bytes bytes = pointer_bytes(call.args[N], as_enum(v[type_at]));
    if (!bytes && call.args[N].values != std::vector<double>{0})
      return CallError{call.args[N].where, call.name + ": a buffer offset (vertex buffer objects are not modelled)"};
    f(gl, v, bytes);
    return std::nullopt;
  };
}

void add_vertex_array_calls(std::map<std::string, Handler, std::less<>>& t) {
  using B = VertexArrays::Bytes;
  auto data = [](const B& b) -> const void* { return b ? b->data() : nullptr; };
  t["glEnableClientState"] = scalars<1>([](DisplayListApi& gl, const A1& v) { gl.arrays().EnableClientState(gl, as_enum(v[0]), true); });
  t["glDisableClientState"] = scalars<1>([](DisplayListApi& gl, const A1& v) { gl.arrays().EnableClientState(gl, as_enum(v[0]), false); });
  t["glVertexPointer"] = pointer_call<3>(1, [=](DisplayListApi& gl, const A3& v, const B& b) {
    gl.arrays().VertexPointer(gl, as_int(v[0]), as_enum(v[1]), as_int(v[2]), data(b), b);
  });
  t["glNormalPointer"] = pointer_call<2>(0, [=](DisplayListApi& gl, const A2& v, const B& b) {
    gl.arrays().NormalPointer(gl, as_enum(v[0]), as_int(v[1]), data(b), b);
  });
  t["glColorPointer"] = pointer_call<3>(1, [=](DisplayListApi& gl, const A3& v, const B& b) {
    gl.arrays().ColorPointer(gl, as_int(v[0]), as_enum(v[1]), as_int(v[2]), data(b), b);
  });
  t["glInterleavedArrays"] = pointer_call<2>(1, [=](DisplayListApi& gl, const A2& v, const B& b) {
    gl.arrays().InterleavedArrays(gl, as_enum(v[0]), as_int(v[1]), data(b), b);  // a {...} array packs as floats
  });
  t["glPushClientAttrib"] = scalars<1>([](DisplayListApi& gl, const A1& v) { gl.arrays().PushClientAttrib(gl, as_enum(v[0])); });
  t["glPopClientAttrib"] = scalars<0>([](DisplayListApi& gl, const std::array<double, 0>&) { gl.arrays().PopClientAttrib(gl); });
  t["glArrayElement"] = [](const ScriptCall& call, DisplayListApi& gl) -> std::optional<CallError> {
    Args a(call);
    double i = 0;
    if (auto e = a.expect_count(1)) return e;
    if (auto e = a.scalar(0, i)) return e;
    return draw_error(call, gl.arrays().ArrayElement(gl, as_int(i)));
  };
  t["glDrawArrays"] = [](const ScriptCall& call, DisplayListApi& gl) -> std::optional<CallError> {
    Args a(call);
    std::array<double, 3> v{};
    if (auto e = a.expect_count(3)) return e;
    for (size_t i = 0; i < 3; ++i)
      if (auto e = a.scalar(i, v[i])) return e;
    return draw_error(call, gl.arrays().DrawArrays(gl, as_enum(v[0]), as_int(v[1]), as_int(v[2])));
  };
  // glDrawElements(mode, count, type, indices) and glDrawRangeElements(mode, start, end, count,
  // type, indices): the indices are a blob or a {...} array.
  auto elements = [](bool range) {
    return [range](const ScriptCall& call, DisplayListApi& gl) -> std::optional<CallError> {
      Args a(call);
      const size_t n = range ? 5 : 3;
      if (auto e = a.expect_count(n + 1)) return e;
      std::array<double, 5> v{};
      for (size_t i = 0; i < n; ++i)
        if (auto e = a.scalar(i, v[i])) return e;
      const GLenum type = as_enum(v[n - 1]);
      const B indices = pointer_bytes(call.args[n], type);
      if (!indices) return CallError{call.args[n].where, call.name + ": the indices must be an array {...} or a blob"};
      const std::string m = range ? gl.arrays().DrawRangeElements(gl, as_enum(v[0]), as_enum(v[1]), as_enum(v[2]), as_int(v[3]),
                                                                   type, indices->data(), indices->size())
                                  : gl.arrays().DrawElements(gl, as_enum(v[0]), as_int(v[1]), type, indices->data(), indices->size());
      return draw_error(call, m);
    };
  };
  t["glDrawElements"] = elements(false);
  t["glDrawRangeElements"] = elements(true);
  t["glMultiDrawArrays"] = [](const ScriptCall& call, DisplayListApi& gl) -> std::optional<CallError> {
    Args a(call);
    double mode = 0, primcount = 0;
    if (auto e = a.expect_count(4)) return e;
    if (auto e = a.scalar(0, mode)) return e;
    if (auto e = a.scalar(3, primcount)) return e;
    const size_t n = static_cast<size_t>(std::max(0, as_int(primcount)));
    std::vector<double> first, count;
    if (auto e = a.array(1, n, first)) return e;
    if (auto e = a.array(2, n, count)) return e;
    const std::vector<GLint> f = to_ints(first), c = to_ints(count);
    return draw_error(call, gl.arrays().MultiDrawArrays(gl, as_enum(mode), f.data(), c.data(), as_int(primcount)));
  };
  // Arrays that ffl does not read: accepted with any arguments.
  for (const char* name : {"glTexCoordPointer", "glIndexPointer", "glEdgeFlagPointer", "glFogCoordPointer",
                           "glSecondaryColorPointer", "glClientActiveTexture"})
    t[name] = [](const ScriptCall&, DisplayListApi&) -> std::optional<CallError> { return std::nullopt; };
}

const std::map<std::string, Handler, std::less<>>& handlers() {
  static const std::map<std::string, Handler, std::less<>> table = [] {
    std::map<std::string, Handler, std::less<>> t;
    t["glEnable"] = scalars<1>([](GlApi& api, const A1& v) { api.Enable(as_enum(v[0])); });
    t["glDisable"] = scalars<1>([](GlApi& api, const A1& v) { api.Disable(as_enum(v[0])); });

    // glLight*: (light, pname, value)
    t["glLightf"] = scalars<3>([](GlApi& api, const A3& v) { api.Lightf(as_enum(v[0]), as_enum(v[1]), f32(v[2])); });
    t["glLighti"] = scalars<3>([](GlApi& api, const A3& v) { api.Lighti(as_enum(v[0]), as_enum(v[1]), as_int(v[2])); });
    t["glMaterialf"] = scalars<3>([](GlApi& api, const A3& v) { api.Materialf(as_enum(v[0]), as_enum(v[1]), f32(v[2])); });
    t["glMateriali"] = scalars<3>([](GlApi& api, const A3& v) { api.Materiali(as_enum(v[0]), as_enum(v[1]), as_int(v[2])); });
    t["glLightModelf"] = scalars<2>([](GlApi& api, const A2& v) { api.LightModelf(as_enum(v[0]), f32(v[1])); });
    t["glLightModeli"] = scalars<2>([](GlApi& api, const A2& v) { api.LightModeli(as_enum(v[0]), as_int(v[1])); });
    using V = std::vector<double>;
    using I2 = std::array<double, 2>;
    t["glLightfv"] = vector_parameter(2, light_values, [](GlApi& api, const I2& i, const V& v) {
      api.Lightfv(as_enum(i[0]), as_enum(i[1]), to_floats(v).data());
    });
    t["glLightiv"] = vector_parameter(2, light_values, [](GlApi& api, const I2& i, const V& v) {
      api.Lightiv(as_enum(i[0]), as_enum(i[1]), to_ints(v).data());
    });
    t["glMaterialfv"] = vector_parameter(2, material_values, [](GlApi& api, const I2& i, const V& v) {
      api.Materialfv(as_enum(i[0]), as_enum(i[1]), to_floats(v).data());
    });
    t["glMaterialiv"] = vector_parameter(2, material_values, [](GlApi& api, const I2& i, const V& v) {
      api.Materialiv(as_enum(i[0]), as_enum(i[1]), to_ints(v).data());
    });
    t["glLightModelfv"] = vector_parameter(1, light_model_values, [](GlApi& api, const I2& i, const V& v) {
      api.LightModelfv(as_enum(i[0]), to_floats(v).data());
    });
    t["glLightModeliv"] = vector_parameter(1, light_model_values, [](GlApi& api, const I2& i, const V& v) {
      api.LightModeliv(as_enum(i[0]), to_ints(v).data());
    });
    t["glColorMaterial"] = scalars<2>([](GlApi& api, const A2& v) { api.ColorMaterial(as_enum(v[0]), as_enum(v[1])); });
    t["glShadeModel"] = scalars<1>([](GlApi& api, const A1& v) { api.ShadeModel(as_enum(v[0])); });
    t["glFrontFace"] = scalars<1>([](GlApi& api, const A1& v) { api.FrontFace(as_enum(v[0])); });

    t["glMatrixMode"] = scalars<1>([](GlApi& api, const A1& v) { api.MatrixMode(as_enum(v[0])); });
    t["glLoadIdentity"] = scalars<0>([](GlApi& api, const std::array<double, 0>&) { api.LoadIdentity(); });
    t["glPushMatrix"] = scalars<0>([](GlApi& api, const std::array<double, 0>&) { api.PushMatrix(); });
    t["glPopMatrix"] = scalars<0>([](GlApi& api, const std::array<double, 0>&) { api.PopMatrix(); });
    auto load_f = [](GlApi& api, const double* m) { api.LoadMatrixf(to_floats(V(m, m + 16)).data()); };
    auto load_d = [](GlApi& api, const double* m) { api.LoadMatrixd(m); };
    auto mult_f = [](GlApi& api, const double* m) { api.MultMatrixf(to_floats(V(m, m + 16)).data()); };
    auto mult_d = [](GlApi& api, const double* m) { api.MultMatrixd(m); };
    t["glLoadMatrixf"] = matrix_call(false, load_f);
    t["glLoadMatrixd"] = matrix_call(false, load_d);
    t["glMultMatrixf"] = matrix_call(false, mult_f);
    t["glMultMatrixd"] = matrix_call(false, mult_d);
    t["glLoadTransposeMatrixf"] = matrix_call(true, load_f);
    t["glLoadTransposeMatrixd"] = matrix_call(true, load_d);
    t["glMultTransposeMatrixf"] = matrix_call(true, mult_f);
    t["glMultTransposeMatrixd"] = matrix_call(true, mult_d);
    for (const char* suffix : {"f", "d"}) {
      const std::string s = suffix;
      t["glTranslate" + s] = scalars<3>([](GlApi& api, const A3& v) { api.Translatef(f32(v[0]), f32(v[1]), f32(v[2])); });
      t["glScale" + s] = scalars<3>([](GlApi& api, const A3& v) { api.Scalef(f32(v[0]), f32(v[1]), f32(v[2])); });
      t["glRotate" + s] =
          scalars<4>([](GlApi& api, const A4& v) { api.Rotatef(f32(v[0]), f32(v[1]), f32(v[2]), f32(v[3])); });
    }
    t["glFrustum"] = scalars<6>([](GlApi& api, const A6& v) { api.Frustum(v[0], v[1], v[2], v[3], v[4], v[5]); });
    t["glOrtho"] = scalars<6>([](GlApi& api, const A6& v) { api.Ortho(v[0], v[1], v[2], v[3], v[4], v[5]); });
    t["gluPerspective"] = scalars<4>(glu_perspective_call);
    // gluOrtho2D is glOrtho with the depth range [-1, 1], as GLU defines it.
    t["gluOrtho2D"] = scalars<4>([](GlApi& api, const A4& v) { api.Ortho(v[0], v[1], v[2], v[3], -1, 1); });
    t["gluLookAt"] = scalars<9>(glu_look_at_call);

    t["glBegin"] = scalars<1>([](GlApi& api, const A1& v) { api.Begin(as_enum(v[0])); });
    t["glEnd"] = scalars<0>([](GlApi& api, const std::array<double, 0>&) { api.End(); });
    for (const char* suffix : {"f", "d"}) {
      const std::string s = suffix;
      t["glVertex2" + s] = scalars<2>([](GlApi& api, const A2& v) { vertex(api, v[0], v[1], 0, 1); });
      t["glVertex3" + s] = scalars<3>([](GlApi& api, const A3& v) { vertex(api, v[0], v[1], v[2], 1); });
      t["glVertex4" + s] = scalars<4>([](GlApi& api, const A4& v) { vertex(api, v[0], v[1], v[2], v[3]); });
      t["glVertex2" + s + "v"] = vector_of<2>([](GlApi& api, const A2& v) { vertex(api, v[0], v[1], 0, 1); });
      t["glVertex3" + s + "v"] = vector_of<3>([](GlApi& api, const A3& v) { vertex(api, v[0], v[1], v[2], 1); });
      t["glVertex4" + s + "v"] = vector_of<4>([](GlApi& api, const A4& v) { vertex(api, v[0], v[1], v[2], v[3]); });
      t["glNormal3" + s] = scalars<3>([](GlApi& api, const A3& v) { api.Normal3f(f32(v[0]), f32(v[1]), f32(v[2])); });
      t["glNormal3" + s + "v"] =
          vector_of<3>([](GlApi& api, const A3& v) { api.Normal3f(f32(v[0]), f32(v[1]), f32(v[2])); });
      t["glColor3" + s] = scalars<3>([](GlApi& api, const A3& v) { api.Color4f(f32(v[0]), f32(v[1]), f32(v[2]), 1); });
      t["glColor4" + s] =
          scalars<4>([](GlApi& api, const A4& v) { api.Color4f(f32(v[0]), f32(v[1]), f32(v[2]), f32(v[3])); });
      t["glColor3" + s + "v"] =
          vector_of<3>([](GlApi& api, const A3& v) { api.Color4f(f32(v[0]), f32(v[1]), f32(v[2]), 1); });
      t["glColor4" + s + "v"] =
          vector_of<4>([](GlApi& api, const A4& v) { api.Color4f(f32(v[0]), f32(v[1]), f32(v[2]), f32(v[3])); });
    }
    // Integer normals map to [-1,1] and unsigned byte colours to [0,1] (GL 2.1 table 2.9).
    const std::pair<const char*, int> normal_types[] = {{"b", 8}, {"s", 16}, {"i", 32}};
    for (const auto& [suffix, bits] : normal_types) {
      const int b = bits;
      auto normal = [b](GlApi& api, const A3& v) {
        api.Normal3f(signed_to_float(v[0], b), signed_to_float(v[1], b), signed_to_float(v[2], b));
      };
      t[std::string("glNormal3") + suffix] = scalars<3>(normal);
      t[std::string("glNormal3") + suffix + "v"] = vector_of<3>(normal);
    }
    auto ub = [](double c) { return static_cast<float>(c / 255.0); };
    auto color3ub = [ub](GlApi& api, const A3& v) { api.Color4f(ub(v[0]), ub(v[1]), ub(v[2]), 1); };
    auto color4ub = [ub](GlApi& api, const A4& v) { api.Color4f(ub(v[0]), ub(v[1]), ub(v[2]), ub(v[3])); };
    t["glColor3ub"] = scalars<3>(color3ub);
    t["glColor3ubv"] = vector_of<3>(color3ub);
    t["glColor4ub"] = scalars<4>(color4ub);
    t["glColor4ubv"] = vector_of<4>(color4ub);

    t["glPushAttrib"] = scalars<1>([](GlApi& api, const A1& v) { api.PushAttrib(as_enum(v[0])); });
    t["glPopAttrib"] = scalars<0>([](GlApi& api, const std::array<double, 0>&) { api.PopAttrib(); });
    t["glViewport"] = scalars<4>([](GlApi& api, const A4& v) {
      api.Viewport(as_int(v[0]), as_int(v[1]), as_int(v[2]), as_int(v[3]));
    });
    for (const char* suffix : {"f", "d"}) {
      const std::string s = suffix;
      t["glMap1" + s] = map_call(1);
      t["glMap2" + s] = map_call(2);
      t["glMapGrid1" + s] = scalars<3>([](GlApi& api, const A3& v) { api.MapGrid1f(as_int(v[0]), f32(v[1]), f32(v[2])); });
      t["glMapGrid2" + s] = scalars<6>([](GlApi& api, const std::array<double, 6>& v) {
        api.MapGrid2f(as_int(v[0]), f32(v[1]), f32(v[2]), as_int(v[3]), f32(v[4]), f32(v[5]));
      });
      t["glEvalCoord1" + s] = scalars<1>([](GlApi& api, const A1& v) { api.EvalCoord1f(f32(v[0])); });
      t["glEvalCoord2" + s] = scalars<2>([](GlApi& api, const A2& v) { api.EvalCoord2f(f32(v[0]), f32(v[1])); });
      t["glEvalCoord1" + s + "v"] = vector_of<1>([](GlApi& api, const A1& v) { api.EvalCoord1f(f32(v[0])); });
      t["glEvalCoord2" + s + "v"] = vector_of<2>([](GlApi& api, const A2& v) { api.EvalCoord2f(f32(v[0]), f32(v[1])); });
    }
    t["glEvalPoint1"] = scalars<1>([](GlApi& api, const A1& v) { api.EvalPoint1(as_int(v[0])); });
    t["glEvalPoint2"] = scalars<2>([](GlApi& api, const A2& v) { api.EvalPoint2(as_int(v[0]), as_int(v[1])); });
    t["glEvalMesh1"] = scalars<3>([](GlApi& api, const A3& v) { api.EvalMesh1(as_enum(v[0]), as_int(v[1]), as_int(v[2])); });
    t["glEvalMesh2"] = scalars<5>([](GlApi& api, const std::array<double, 5>& v) {
      api.EvalMesh2(as_enum(v[0]), as_int(v[1]), as_int(v[2]), as_int(v[3]), as_int(v[4]));
    });
    t["glDepthFunc"] = scalars<1>([](GlApi& api, const A1& v) { api.DepthFunc(as_enum(v[0])); });
    t["glDepthMask"] = scalars<1>([](GlApi& api, const A1& v) { api.DepthMask(v[0] != 0); });
    t["glCullFace"] = scalars<1>([](GlApi& api, const A1& v) { api.CullFace(as_enum(v[0])); });
    t["glPolygonMode"] = scalars<2>([](GlApi& api, const A2& v) { api.PolygonMode(as_enum(v[0]), as_enum(v[1])); });
    t["glScissor"] = scalars<4>([](GlApi& api, const A4& v) { api.Scissor(as_int(v[0]), as_int(v[1]), as_int(v[2]), as_int(v[3])); });
    t["glPointSize"] = scalars<1>([](GlApi& api, const A1& v) { api.PointSize(f32(v[0])); });
    t["glPolygonOffset"] = scalars<2>([](GlApi& api, const A2& v) { api.PolygonOffset(f32(v[0]), f32(v[1])); });
    t["glLineWidth"] = scalars<1>([](GlApi& api, const A1& v) { api.LineWidth(f32(v[0])); });
    t["glClearColor"] = scalars<4>([](GlApi& api, const A4& v) { api.ClearColor(f32(v[0]), f32(v[1]), f32(v[2]), f32(v[3])); });
    t["glClearDepth"] = scalars<1>([](GlApi& api, const A1& v) { api.ClearDepth(v[0]); });
    t["glClear"] = scalars<1>([](GlApi& api, const A1& v) { api.Clear(as_enum(v[0])); });

    t["glGenLists"] = scalars<1>([](DisplayListApi& gl, const A1& v) { gl.GenLists(as_int(v[0])); });
    t["glNewList"] = scalars<2>([](DisplayListApi& gl, const A2& v) { gl.NewList(as_enum(v[0]), as_enum(v[1])); });
    t["glEndList"] = scalars<0>([](DisplayListApi& gl, const std::array<double, 0>&) { gl.EndList(); });
    t["glCallList"] = scalars<1>([](DisplayListApi& gl, const A1& v) { gl.CallList(as_enum(v[0])); });
    t["glListBase"] = scalars<1>([](DisplayListApi& gl, const A1& v) { gl.ListBase(as_enum(v[0])); });
    t["glDeleteLists"] = scalars<2>([](DisplayListApi& gl, const A2& v) { gl.DeleteLists(as_enum(v[0]), as_int(v[1])); });
    t["glIsList"] = scalars<1>([](DisplayListApi& gl, const A1& v) { gl.IsList(as_enum(v[0])); });
    t["glCallLists"] = call_lists;
    add_vertex_array_calls(t);

    for (const bool wire : {false, true}) {
      const std::string form = wire ? "glutWire" : "glutSolid";
      t[form + "Sphere"] = tessellated<3>(1, [wire](GlApi& api, const A3& v) { glut_sphere(api, wire, v[0], as_int(v[1]), as_int(v[2])); });
      t[form + "Cone"] = tessellated<4>(2, [wire](GlApi& api, const A4& v) {
        glut_cone(api, wire, v[0], v[1], as_int(v[2]), as_int(v[3]));
      });
      t[form + "Cylinder"] = tessellated<4>(2, [wire](GlApi& api, const A4& v) {
        glut_cylinder(api, wire, v[0], v[1], as_int(v[2]), as_int(v[3]));
      });
      t[form + "Torus"] = tessellated<4>(2, [wire](GlApi& api, const A4& v) {
        glut_torus(api, wire, v[0], v[1], as_int(v[2]), as_int(v[3]));
      });
      t[form + "Cube"] = scalars<1>([wire](GlApi& api, const A1& v) { glut_cube(api, wire, v[0]); });
      t[form + "Tetrahedron"] = scalars<0>([wire](GlApi& api, const std::array<double, 0>&) { glut_tetrahedron(api, wire); });
      t[form + "Octahedron"] = scalars<0>([wire](GlApi& api, const std::array<double, 0>&) { glut_octahedron(api, wire); });
      t[form + "Dodecahedron"] = scalars<0>([wire](GlApi& api, const std::array<double, 0>&) { glut_dodecahedron(api, wire); });
      t[form + "Icosahedron"] = scalars<0>([wire](GlApi& api, const std::array<double, 0>&) { glut_icosahedron(api, wire); });
      t[form + "Teapot"] = scalars<1>([wire](GlApi& api, const A1& v) { glut_teapot(api, wire, v[0]); });
      t[form + "Teacup"] = scalars<1>([wire](GlApi& api, const A1& v) { glut_teacup(api, wire, v[0]); });
      t[form + "Teaspoon"] = scalars<1>([wire](GlApi& api, const A1& v) { glut_teaspoon(api, wire, v[0]); });
      t[form + "RhombicDodecahedron"] = scalars<0>([wire](GlApi& api, const std::array<double, 0>&) {
        glut_rhombic_dodecahedron(api, wire);
      });
    }
    return t;
  }();
  return table;
}

constexpr std::string_view kFrameEnds[] = {"glXSwapBuffers", "eglSwapBuffers", "wglSwapBuffers", "glutSwapBuffers"};

}  // namespace

bool is_frame_end(std::string_view name) {
  return std::find(std::begin(kFrameEnds), std::end(kFrameEnds), name) != std::end(kFrameEnds);
}

bool is_supported_call(std::string_view name) { return handlers().count(name) > 0 || is_frame_end(name); }

int frame_count(const Script& script) {
  int swaps = 0;
  bool after_last_swap = false;  // any call after the last swap makes one more frame
  for (const ScriptCall& call : script.calls) {
    if (is_frame_end(call.name)) {
      ++swaps;
      after_last_swap = false;
    } else {
      after_last_swap = true;
    }
  }
  return swaps + (after_last_swap || swaps == 0 ? 1 : 0);
}

std::optional<FrameRange> parse_frame_range(std::string_view text) {
  auto number = [](std::string_view s, int& out) {
    if (s.empty() || s.size() > 9) return false;
    out = 0;
    for (char c : s) {
      if (c < '0' || c > '9') return false;
      out = out * 10 + (c - '0');
    }
    return true;
  };
  FrameRange r;
  const size_t dash = text.find('-');
  if (dash == std::string_view::npos) {
    if (!number(text, r.first)) return std::nullopt;
    r.last = r.first;
  } else if (!number(text.substr(0, dash), r.first) || !number(text.substr(dash + 1), r.last) || r.last < r.first) {
    return std::nullopt;
  }
  return r;
}

ReplayResult replay(const Script& script, GlApi& target, const ReplayOptions& options) {
  ReplayResult result;
  DisplayListApi api(target);
  api.arrays().set_match_mesa(options.match_mesa);
  api.set_executed_call_limit(options.list_call_limit);
  // Hand-written scripts have always been drawn depth-tested (GL_LESS); a traced program sets
  // its own depth state.
  if (!script.from_trace) api.Enable(gl::DEPTH_TEST);
  api.GetError();  // start from a clean error flag
  int frame = 0;
  api.set_drawing(script.frames.contains(frame));
  for (const ScriptCall& call : script.calls) {
    if (is_frame_end(call.name)) {  // its arguments (display, surface) do not matter here
      api.set_drawing(script.frames.contains(++frame));
      continue;
    }
    const auto it = handlers().find(call.name);
    if (it == handlers().end()) {  // parse_script drops these; a hand-built Script may not
      result.error = Diagnostic{Diagnostic::Severity::Error, script.file, call.where, true, "unsupported call " + call.name};
      return result;
    }
    if (auto e = it->second(call, api)) {
      result.error = Diagnostic{Diagnostic::Severity::Error, script.file, e->where, true, e->message};
      return result;
    }
    // A real GL may hold several error flags; ffl's Context holds one. Report each once.
    for (int flags = 0; flags < 8; ++flags) {
      const GLenum err = api.GetError();
      if (err == gl::NO_ERROR) break;
      result.warnings.push_back(Diagnostic{Diagnostic::Severity::Warning, script.file, call.where, false,
                                           enum_name(err) + " in " + call.name});
    }
  }
  return result;
}

}  // namespace ffl

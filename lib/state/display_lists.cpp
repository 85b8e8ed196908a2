// State stage: display lists, GL 2.1 section 5.4. Recorded calls hold copies of their arguments
// (a pointer argument is copied for as many values as GL reads), so a list never refers to the
// caller's memory; each call is validated by the target when the list runs, as GL validates it.
#include "ffl/display_lists.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <vector>

#include "ffl/evaluators.h"

namespace ffl {
namespace {

// The values GL reads through a pointer argument, copied; none for a null pointer, which the
// target then rejects when the list runs.
template <class T, size_t N>
std::optional<std::array<T, N>> copy_values(const T* p, int count) {
  if (p == nullptr) return std::nullopt;
  std::array<T, N> out{};
  std::copy_n(p, std::clamp(count, 0, static_cast<int>(N)), out.begin());
  return out;
}

template <class T, size_t N>
const T* pointer_to(const std::optional<std::array<T, N>>& values) {
  return values ? values->data() : nullptr;
}

// GL_BYTE ... GL_FLOAT, GL_2_BYTES, GL_3_BYTES and GL_4_BYTES are consecutive values.
bool is_list_name_type(GLenum type) { return type >= gl::BYTE && type <= gl::FOUR_BYTES; }

// The list names glCallLists reads from `data`, GL 2.1 section 5.4: signed and unsigned
// integers as they are, floats truncated, GL_n_BYTES as big-endian unsigned n-byte numbers.
// `type` is one that is_list_name_type accepts.
std::vector<GLuint> list_names(GLsizei n, GLenum type, const void* data) {
  std::vector<GLuint> out(static_cast<size_t>(n));
  const auto* bytes = static_cast<const unsigned char*>(data);
  auto read = [&]<class T>(T, size_t i) {
    T v;
    std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
    return v;
  };
  for (size_t i = 0; i < out.size(); ++i) {
    switch (type) {
      case gl::BYTE: out[i] = static_cast<GLuint>(read(std::int8_t{}, i)); break;
      case gl::UNSIGNED_BYTE: out[i] = read(std::uint8_t{}, i); break;
      case gl::SHORT: out[i] = static_cast<GLuint>(read(std::int16_t{}, i)); break;
      case gl::UNSIGNED_SHORT: out[i] = read(std::uint16_t{}, i); break;
      case gl::INT: out[i] = static_cast<GLuint>(read(std::int32_t{}, i)); break;
      case gl::UNSIGNED_INT: out[i] = read(std::uint32_t{}, i); break;
      case gl::FLOAT: {
        // Converting a float outside GLint's range is undefined: saturate, NaN as 0.
        const float f = read(float{}, i);
        out[i] = f != f ? 0u : static_cast<GLuint>(static_cast<GLint>(std::clamp(f, -2147483648.0f, 2147483520.0f)));
        break;
      }
      case gl::TWO_BYTES: case gl::THREE_BYTES: case gl::FOUR_BYTES: {
        const size_t width = 2 + (type - gl::TWO_BYTES);
        GLuint v = 0;
        for (size_t b = 0; b < width; ++b) v = (v << 8) | bytes[i * width + b];
        out[i] = v;
        break;
      }
      default: break;
    }
  }
  return out;
}

}  // namespace

void DisplayListApi::record_error(GLenum error) {
  ++errors_recorded_;
  if (error_ != gl::NO_ERROR) return;
  // One flag over both: an error the target already holds came first.
  error_ = target_.GetError();
  if (error_ == gl::NO_ERROR) error_ = error;
}

GLenum DisplayListApi::GetError() {
  if (error_ == gl::NO_ERROR) return target_.GetError();
  const GLenum e = error_;
  error_ = gl::NO_ERROR;
  target_.GetError();  // anything the target found since came later, and one flag drops it
  return e;
}

bool DisplayListApi::reject_inside_begin_end() {
  if (inside_begin_end_) record_error(gl::INVALID_OPERATION);
  return inside_begin_end_;
}

template <class F>
void DisplayListApi::issue(F&& command, CallKind kind, glm::vec4 value) {
  if (compiling_) {
    note_compiled(kind, value);
    compiling_->commands.emplace_back(command);
    if (!compile_and_execute_) return;
  }
  command(target_);
}

void DisplayListApi::LastAttributes::take(const LastAttributes& later) {
  if (later.normal_set) normal = later.normal, normal_set = true;
  if (later.color_set) color = later.color, color_set = true;
  if (later.texcoord_set) texcoord = later.texcoord, texcoord_set = true;
}

void DisplayListApi::LastAttributes::apply(GlApi& gl) const {
  if (normal_set) gl.Normal3f(normal.x, normal.y, normal.z);
  if (color_set) gl.Color4f(color.r, color.g, color.b, color.a);
  if (texcoord_set) gl.TexCoord4f(texcoord.s, texcoord.t, texcoord.p, texcoord.q);
}

// Follows the list being compiled for primitives that can be kept (ListPrimitive): a glBegin of
// a valid mode opens one, any call but an attribute or a vertex spoils it, and its glEnd keeps it
// if it has vertices. Kept primitives with only attribute calls between them form a run. Called
// before the command is appended.
void DisplayListApi::note_compiled(CallKind kind, const glm::vec4& value) {
  const std::size_t at = compiling_->commands.size();
  auto note_attribute = [&](LastAttributes& a) {
    if (kind == CallKind::Normal) a.normal = value, a.normal_set = true;
    if (kind == CallKind::Color) a.color = value, a.color_set = true;
    if (kind == CallKind::TexCoord) a.texcoord = value, a.texcoord_set = true;
  };
  switch (kind) {
    case CallKind::Begin:
      open_valid_ = false;
      if (value.x <= gl::POLYGON && !compiling_inside_) {
        open_ = KeptPrimitive{};
        open_valid_ = true;
        open_.primitive.list = compiling_->id;
        open_.primitive.mode = static_cast<GLenum>(value.x);
        open_.begin = at;
        open_vertex_seen_ = false;
      } else {
        close_run();
      }
      compiling_inside_ = true;
      return;
    case CallKind::End:
      if (open_valid_ && open_.primitive.vertices > 0) {
        open_.end = at;
        open_.primitive.index = static_cast<std::uint32_t>(compiling_->primitives.size());
        compiling_->primitives.push_back(open_);
        extend_run(open_);
      } else {
        close_run();
      }
      open_valid_ = false;
      compiling_inside_ = false;
      return;
    case CallKind::Vertex:
      if (!open_valid_) {
        if (!compiling_inside_) close_run();
        return;
      }
      if (!open_vertex_seen_) {
        open_.primitive.inherits_normal = !open_.last.normal_set;
        open_.primitive.inherits_color = !open_.last.color_set;
        open_.primitive.inherits_texcoord = !open_.last.texcoord_set;
        open_vertex_seen_ = true;
      }
      ++open_.primitive.vertices;
      return;
    case CallKind::Normal:
    case CallKind::Color:
    case CallKind::TexCoord:
      if (open_valid_) note_attribute(open_.last);
      else if (run_open_ && !compiling_inside_) note_attribute(run_.pending);
      return;
    case CallKind::Other:
      open_valid_ = false;
      close_run();
      return;
  }
}

// A kept primitive just ended: it joins the open run (its attribute calls since then are the
// run's), or starts one.
void DisplayListApi::extend_run(const KeptPrimitive& kept) {
  if (!run_open_) {
    run_ = KeptRun{};
    run_.begin = kept.begin;
    run_open_ = true;
  }
  run_.last.take(run_.pending);
  ListPrimitive member = kept.primitive;
  member.inherits_normal = member.inherits_normal && !run_.last.normal_set;
  member.inherits_color = member.inherits_color && !run_.last.color_set;
  member.inherits_texcoord = member.inherits_texcoord && !run_.last.texcoord_set;
  run_.members.push_back(member);
  run_.last.take(kept.last);
  run_.pending = LastAttributes{};
  run_.end = kept.end;
}

void DisplayListApi::close_run() {
  if (run_open_ && run_.members.size() >= 2) compiling_->runs.push_back(std::move(run_));
  run_open_ = false;
}

void DisplayListApi::forget(const List& list) {
  if (handler_ && !list.primitives.empty()) handler_->forget(list.id);
}

void DisplayListApi::foreign(std::function<void()> call) {
  issue([call = std::move(call)](GlApi&) { call(); });
}

// ---------------------------------------------------------------- the list calls

GLuint DisplayListApi::GenLists(GLsizei range) {
  if (reject_inside_begin_end()) return 0;
  if (range < 0) {
    record_error(gl::INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  if (highest_name_ > ~GLuint(0) - static_cast<GLuint>(range)) {
    record_error(gl::OUT_OF_MEMORY);  // no block of that many unused names is left above
    return 0;
  }
  const GLuint first = highest_name_ + 1;
  for (GLuint i = 0; i < static_cast<GLuint>(range); ++i) lists_[first + i];
  highest_name_ = first + static_cast<GLuint>(range) - 1;
  return first;
}

void DisplayListApi::NewList(GLuint list, GLenum mode) {
  if (list == 0) return record_error(gl::INVALID_VALUE);
  if (mode != gl::COMPILE && mode != gl::COMPILE_AND_EXECUTE) return record_error(gl::INVALID_ENUM);
  if (compiling_ || reject_inside_begin_end()) return record_error(gl::INVALID_OPERATION);
  compiling_ = std::make_unique<List>();
  compiling_->id = next_list_id_++;
  open_valid_ = false;
  run_open_ = false;
  compiling_inside_ = false;
  compiling_name_ = list;
  compile_and_execute_ = mode == gl::COMPILE_AND_EXECUTE;
}

void DisplayListApi::EndList() {
  if (!compiling_ || reject_inside_begin_end()) return record_error(gl::INVALID_OPERATION);
  close_run();
  // The old contents stay callable until here: the list being compiled may call its own name.
  List& replaced = lists_[compiling_name_];
  forget(replaced);
  replaced = std::move(*compiling_);
  highest_name_ = std::max(highest_name_, compiling_name_);
  compiling_.reset();
  compiling_name_ = 0;
}

void DisplayListApi::execute(GLuint list) {
  if (depth_ >= kMaxNesting) return;
  const auto it = lists_.find(list);
  if (it == lists_.end()) return;  // GL: calling an unused name does nothing
  if (depth_ == 0) executed_ = 0;  // an outermost call: a fresh budget
  ++depth_;
  const List& l = it->second;
  std::size_t next_kept = 0, next_run = 0;
  // The handler may draw a run of kept primitives, or one, if the whole of it fits the budget.
  auto handler_may_draw = [&](std::size_t begin, std::size_t end) {
    return handler_ && drawing_ && !inside_begin_end_ && executed_ - 1 + (end - begin + 1) <= executed_call_limit_;
  };
  // The calls from `begin` to `end` were drawn by the handler: they count against the budget,
  // and the current attributes are left as they would have.
  auto skip = [&](std::size_t& i, std::size_t end, const LastAttributes& last) {
    executed_ += end - i;
    i = end;
    while (next_kept < l.primitives.size() && l.primitives[next_kept].begin <= end) ++next_kept;
    last.apply(target_);
  };
  for (std::size_t i = 0; i < l.commands.size(); ++i) {
    if (++executed_ > executed_call_limit_) {
      if (executed_ == executed_call_limit_ + 1) record_error(gl::OUT_OF_MEMORY);
      break;
    }
    if (next_run < l.runs.size() && l.runs[next_run].begin == i) {
      const KeptRun& run = l.runs[next_run++];
      if (handler_may_draw(run.begin, run.end) && handler_->draw_kept_run(run.members)) {
        skip(i, run.end, run.last);
        continue;
      }
    }
    if (next_kept < l.primitives.size() && l.primitives[next_kept].begin == i) {
      const KeptPrimitive& k = l.primitives[next_kept];
      if (handler_may_draw(k.begin, k.end) && handler_->draw_kept(k.primitive)) {
        skip(i, k.end, k.last);
        continue;
      }
      ++next_kept;
    }
    l.commands[i](target_);
  }
  --depth_;
}

void DisplayListApi::call_lists(const std::vector<GLuint>& offsets) {
  for (GLuint offset : offsets) execute(list_base_ + offset);  // the base current as they run
}

void DisplayListApi::CallList(GLuint list) {
  issue([this, list](GlApi&) { execute(list); });
}

void DisplayListApi::CallLists(GLsizei n, GLenum type, const void* lists) {
  if (n < 0) return record_error(gl::INVALID_VALUE);
  if (!is_list_name_type(type)) return record_error(gl::INVALID_ENUM);
  if (n > 0 && lists == nullptr) return record_error(gl::INVALID_VALUE);
  if (n > kMaxCallListsNames) return record_error(gl::OUT_OF_MEMORY);  // ffl copies the names
  issue([this, names = list_names(n, type, lists)](GlApi&) { call_lists(names); });
}

void DisplayListApi::ListBase(GLuint base) {
  issue([this, base](GlApi&) { list_base_ = base; });
}

void DisplayListApi::DeleteLists(GLuint list, GLsizei range) {
  if (reject_inside_begin_end()) return;
  if (range < 0) return record_error(gl::INVALID_VALUE);
  if (range == 0) return;
  // Names past GLuint's end do not exist; an unused name in the range is ignored.
  const GLuint span = static_cast<GLuint>(range) - 1;
  const GLuint last = list > ~GLuint(0) - span ? ~GLuint(0) : list + span;
  const auto first = lists_.lower_bound(list), end = lists_.upper_bound(last);
  for (auto i = first; i != end; ++i) forget(i->second);
  lists_.erase(first, end);
}

GLboolean DisplayListApi::IsList(GLuint list) {
  if (reject_inside_begin_end()) return 0;
  return lists_.count(list) > 0 ? 1 : 0;
}

bool DisplayListApi::get_list_state(GLenum pname, GLint* value) const {
  switch (pname) {
    case gl::LIST_BASE: *value = static_cast<GLint>(list_base_); return true;
    case gl::LIST_INDEX: *value = static_cast<GLint>(compiling_name_); return true;
    case gl::LIST_MODE:
      *value = compiling_ ? static_cast<GLint>(compile_and_execute_ ? gl::COMPILE_AND_EXECUTE : gl::COMPILE) : 0;
      return true;
    case gl::MAX_LIST_NESTING: *value = kMaxNesting; return true;
    default: return false;
  }
}

// ---------------------------------------------------------------- recorded GL calls

void DisplayListApi::track_begin(GLenum mode) {
  if (!inside_begin_end_ && mode <= gl::POLYGON) inside_begin_end_ = true;
}

void DisplayListApi::Enable(GLenum cap) { issue([=](GlApi& gl) { gl.Enable(cap); }); }
void DisplayListApi::Disable(GLenum cap) { issue([=](GlApi& gl) { gl.Disable(cap); }); }

void DisplayListApi::Lightf(GLenum light, GLenum pname, GLfloat param) {
  issue([=](GlApi& gl) { gl.Lightf(light, pname, param); });
}
void DisplayListApi::Lighti(GLenum light, GLenum pname, GLint param) {
  issue([=](GlApi& gl) { gl.Lighti(light, pname, param); });
}
void DisplayListApi::Lightfv(GLenum light, GLenum pname, const GLfloat* params) {
  issue([=, v = copy_values<GLfloat, 4>(params, light_param_count(pname))](GlApi& gl) {
    gl.Lightfv(light, pname, pointer_to(v));
  });
}
void DisplayListApi::Lightiv(GLenum light, GLenum pname, const GLint* params) {
  issue([=, v = copy_values<GLint, 4>(params, light_param_count(pname))](GlApi& gl) {
    gl.Lightiv(light, pname, pointer_to(v));
  });
}
void DisplayListApi::Materialf(GLenum face, GLenum pname, GLfloat param) {
  issue([=](GlApi& gl) { gl.Materialf(face, pname, param); });
}
void DisplayListApi::Materiali(GLenum face, GLenum pname, GLint param) {
  issue([=](GlApi& gl) { gl.Materiali(face, pname, param); });
}
void DisplayListApi::Materialfv(GLenum face, GLenum pname, const GLfloat* params) {
  issue([=, v = copy_values<GLfloat, 4>(params, material_param_count(pname))](GlApi& gl) {
    gl.Materialfv(face, pname, pointer_to(v));
  });
}
void DisplayListApi::Materialiv(GLenum face, GLenum pname, const GLint* params) {
  issue([=, v = copy_values<GLint, 4>(params, material_param_count(pname))](GlApi& gl) {
    gl.Materialiv(face, pname, pointer_to(v));
  });
}
void DisplayListApi::LightModelf(GLenum pname, GLfloat param) {
  issue([=](GlApi& gl) { gl.LightModelf(pname, param); });
}
void DisplayListApi::LightModeli(GLenum pname, GLint param) {
  issue([=](GlApi& gl) { gl.LightModeli(pname, param); });
}
void DisplayListApi::LightModelfv(GLenum pname, const GLfloat* params) {
  issue([=, v = copy_values<GLfloat, 4>(params, light_model_param_count(pname))](GlApi& gl) {
    gl.LightModelfv(pname, pointer_to(v));
  });
}
void DisplayListApi::LightModeliv(GLenum pname, const GLint* params) {
  issue([=, v = copy_values<GLint, 4>(params, light_model_param_count(pname))](GlApi& gl) {
    gl.LightModeliv(pname, pointer_to(v));
  });
}
void DisplayListApi::ColorMaterial(GLenum face, GLenum mode) {
  issue([=](GlApi& gl) { gl.ColorMaterial(face, mode); });
}
void DisplayListApi::ShadeModel(GLenum mode) { issue([=](GlApi& gl) { gl.ShadeModel(mode); }); }
void DisplayListApi::FrontFace(GLenum mode) { issue([=](GlApi& gl) { gl.FrontFace(mode); }); }

void DisplayListApi::MatrixMode(GLenum mode) { issue([=](GlApi& gl) { gl.MatrixMode(mode); }); }
void DisplayListApi::LoadIdentity() { issue([](GlApi& gl) { gl.LoadIdentity(); }); }
void DisplayListApi::LoadMatrixf(const GLfloat* m) {
  issue([v = copy_values<GLfloat, 16>(m, 16)](GlApi& gl) { gl.LoadMatrixf(pointer_to(v)); });
}
void DisplayListApi::LoadMatrixd(const GLdouble* m) {
  issue([v = copy_values<GLdouble, 16>(m, 16)](GlApi& gl) { gl.LoadMatrixd(pointer_to(v)); });
}
void DisplayListApi::MultMatrixf(const GLfloat* m) {
  issue([v = copy_values<GLfloat, 16>(m, 16)](GlApi& gl) { gl.MultMatrixf(pointer_to(v)); });
}
void DisplayListApi::MultMatrixd(const GLdouble* m) {
  issue([v = copy_values<GLdouble, 16>(m, 16)](GlApi& gl) { gl.MultMatrixd(pointer_to(v)); });
}
void DisplayListApi::PushMatrix() { issue([](GlApi& gl) { gl.PushMatrix(); }); }
void DisplayListApi::PopMatrix() { issue([](GlApi& gl) { gl.PopMatrix(); }); }
void DisplayListApi::Translatef(GLfloat x, GLfloat y, GLfloat z) {
  issue([=](GlApi& gl) { gl.Translatef(x, y, z); });
}
void DisplayListApi::Rotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  issue([=](GlApi& gl) { gl.Rotatef(angle, x, y, z); });
}
void DisplayListApi::Scalef(GLfloat x, GLfloat y, GLfloat z) { issue([=](GlApi& gl) { gl.Scalef(x, y, z); }); }
void DisplayListApi::Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  issue([=](GlApi& gl) { gl.Frustum(l, r, b, t, n, f); });
}
void DisplayListApi::Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  issue([=](GlApi& gl) { gl.Ortho(l, r, b, t, n, f); });
}

void DisplayListApi::Begin(GLenum mode) {
  issue(
      [this, mode](GlApi& gl) {
        track_begin(mode);
        gl.Begin(mode);
      },
      CallKind::Begin, glm::vec4(static_cast<float>(mode), 0, 0, 0));
}
void DisplayListApi::End() {
  issue(
      [this](GlApi& gl) {
        inside_begin_end_ = false;
        gl.End();
      },
      CallKind::End);
}
void DisplayListApi::Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  issue(
      [=, this](GlApi& gl) {
        if (drawing_) gl.Vertex4f(x, y, z, w);
      },
      CallKind::Vertex);
}
void DisplayListApi::IndexedVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w, std::uint32_t element) {
  issue(
      [=, this](GlApi& gl) {
        if (drawing_) gl.IndexedVertex4f(x, y, z, w, element);
      },
      CallKind::Vertex);
}
void DisplayListApi::Normal3f(GLfloat x, GLfloat y, GLfloat z) {
  issue([=](GlApi& gl) { gl.Normal3f(x, y, z); }, CallKind::Normal, glm::vec4(x, y, z, 0));
}
void DisplayListApi::TexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  issue([=](GlApi& gl) { gl.TexCoord4f(s, t, r, q); }, CallKind::TexCoord, glm::vec4(s, t, r, q));
}
void DisplayListApi::Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  issue([=](GlApi& gl) { gl.Color4f(r, g, b, a); }, CallKind::Color, glm::vec4(r, g, b, a));
}

void DisplayListApi::PushAttrib(GLbitfield mask) { issue([=](GlApi& gl) { gl.PushAttrib(mask); }); }
void DisplayListApi::PopAttrib() { issue([](GlApi& gl) { gl.PopAttrib(); }); }

void DisplayListApi::Viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  issue([=](GlApi& gl) { gl.Viewport(x, y, width, height); });
}
// A map's control points are copied packed (GL compiles them into the list); arguments GL
// rejects pass on with no points, for the target to raise GL's error when the list runs.
void DisplayListApi::Map1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  const int k = Evaluators::layout_ok(target, 1, stride, order);
  if (k == 0 || !points) {
    issue([=](GlApi& gl) { gl.Map1f(target, u1, u2, stride, order, nullptr); });
    return;
  }
  std::vector<GLfloat> packed;
  for (GLint i = 0; i < order; ++i) packed.insert(packed.end(), points + i * stride, points + i * stride + k);
  issue([=, packed = std::move(packed)](GlApi& gl) { gl.Map1f(target, u1, u2, k, order, packed.data()); });
}
void DisplayListApi::Map2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
                           GLint vstride, GLint vorder, const GLfloat* points) {
  const int k = Evaluators::layout_ok(target, 2, ustride, uorder, vstride, vorder);
  if (k == 0 || !points) {
    issue([=](GlApi& gl) { gl.Map2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, nullptr); });
    return;
  }
  std::vector<GLfloat> packed;
  for (GLint i = 0; i < uorder; ++i)
    for (GLint j = 0; j < vorder; ++j) {
      const GLfloat* p = points + i * ustride + j * vstride;
      packed.insert(packed.end(), p, p + k);
    }
  issue([=, packed = std::move(packed)](GlApi& gl) { gl.Map2f(target, u1, u2, vorder * k, uorder, v1, v2, k, vorder, packed.data()); });
}
void DisplayListApi::MapGrid1f(GLint n, GLfloat u1, GLfloat u2) { issue([=](GlApi& gl) { gl.MapGrid1f(n, u1, u2); }); }
void DisplayListApi::MapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  issue([=](GlApi& gl) { gl.MapGrid2f(un, u1, u2, vn, v1, v2); });
}
void DisplayListApi::EvalCoord1f(GLfloat u) { issue([=, this](GlApi& gl) { if (drawing_) gl.EvalCoord1f(u); }); }
void DisplayListApi::EvalCoord2f(GLfloat u, GLfloat v) { issue([=, this](GlApi& gl) { if (drawing_) gl.EvalCoord2f(u, v); }); }
void DisplayListApi::EvalPoint1(GLint i) { issue([=, this](GlApi& gl) { if (drawing_) gl.EvalPoint1(i); }); }
void DisplayListApi::EvalPoint2(GLint i, GLint j) { issue([=, this](GlApi& gl) { if (drawing_) gl.EvalPoint2(i, j); }); }
// Evaluated vertices are drawn only in drawn frames, like glVertex.
void DisplayListApi::EvalMesh1(GLenum mode, GLint i1, GLint i2) { issue([=, this](GlApi& gl) { if (drawing_) gl.EvalMesh1(mode, i1, i2); }); }
void DisplayListApi::EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  issue([=, this](GlApi& gl) { if (drawing_) gl.EvalMesh2(mode, i1, i2, j1, j2); });
}
void DisplayListApi::DepthFunc(GLenum func) { issue([=](GlApi& gl) { gl.DepthFunc(func); }); }
void DisplayListApi::DepthMask(GLboolean flag) { issue([=](GlApi& gl) { gl.DepthMask(flag); }); }
void DisplayListApi::CullFace(GLenum mode) { issue([=](GlApi& gl) { gl.CullFace(mode); }); }
void DisplayListApi::PolygonMode(GLenum face, GLenum mode) { issue([=](GlApi& gl) { gl.PolygonMode(face, mode); }); }
void DisplayListApi::Scissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  issue([=](GlApi& gl) { gl.Scissor(x, y, width, height); });
}
void DisplayListApi::PointSize(GLfloat size) { issue([=](GlApi& gl) { gl.PointSize(size); }); }
void DisplayListApi::LineWidth(GLfloat width) { issue([=](GlApi& gl) { gl.LineWidth(width); }); }
void DisplayListApi::PolygonOffset(GLfloat factor, GLfloat units) { issue([=](GlApi& gl) { gl.PolygonOffset(factor, units); }); }
void DisplayListApi::ClearDepth(GLdouble depth) { issue([=](GlApi& gl) { gl.ClearDepth(depth); }); }
void DisplayListApi::ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  issue([=](GlApi& gl) { gl.ClearColor(r, g, b, a); });
}
void DisplayListApi::Clear(GLbitfield mask) {
  issue([=, this](GlApi& gl) {
    if (drawing_) gl.Clear(mask);  // a frame that is not drawn does not clear either
  });
}

}  // namespace ffl

// State stage: client vertex arrays, GL 2.1 section 2.8. Components convert as GL 2.1 table 2.9
// says: normals and signed colours (2c + 1) / (2^b - 1), unsigned colours c / (2^b - 1),
// positions as they are.
#include "ffl/vertex_arrays.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "ffl/display_lists.h"

namespace ffl {
namespace {

constexpr GLenum kVertexArray = 0x8074, kNormalArray = 0x8075, kColorArray = 0x8076, kTexCoordArray = 0x8078;
constexpr GLenum kCurrentTextureCoords = 0x0B03;
// Arrays GL has that ffl accepts without reading: index, edge flags, fog coordinates, secondary
// colours.
constexpr GLenum kUnreadArrays[] = {0x8077, 0x8079, 0x8457, 0x845E};
constexpr GLenum kDouble = 0x140A;
constexpr GLbitfield kClientVertexArrayBit = 0x0002;

int type_bytes(GLenum type) {
  switch (type) {
    case gl::BYTE: case gl::UNSIGNED_BYTE: return 1;
    case gl::SHORT: case gl::UNSIGNED_SHORT: return 2;
    case gl::INT: case gl::UNSIGNED_INT: case gl::FLOAT: return 4;
    case kDouble: return 8;
    default: return 0;
  }
}

template <class T>
double load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<double>(v);
}

// SignedNormalizedMesa: Mesa's normal arrays, c / (2^(b-1) - 1) clamped to -1 (GL 4.2's rule;
// docs/MESA_DIFFERENCES.md, case 7), for --match-mesa.
enum class Conversion { AsIs, SignedNormalized, SignedNormalizedMesa, ColorNormalized };

// One component of `type` at p, converted for its use.
float component(GLenum type, const unsigned char* p, Conversion conversion) {
  double v = 0;
  int bits = 0;
  bool is_signed = true;
  switch (type) {
    case gl::BYTE: v = load<std::int8_t>(p), bits = 8; break;
    case gl::UNSIGNED_BYTE: v = load<std::uint8_t>(p), bits = 8, is_signed = false; break;
    case gl::SHORT: v = load<std::int16_t>(p), bits = 16; break;
    case gl::UNSIGNED_SHORT: v = load<std::uint16_t>(p), bits = 16, is_signed = false; break;
    case gl::INT: v = load<std::int32_t>(p), bits = 32; break;
    case gl::UNSIGNED_INT: v = load<std::uint32_t>(p), bits = 32, is_signed = false; break;
    case gl::FLOAT: return static_cast<float>(load<float>(p));
    case kDouble: return static_cast<float>(load<double>(p));
    default: return 0;
  }
  if (conversion == Conversion::AsIs) return static_cast<float>(v);
  if (conversion == Conversion::SignedNormalizedMesa && is_signed)
    return static_cast<float>(std::max(-1.0, v / (std::ldexp(1.0, bits - 1) - 1.0)));
  const double scale = std::ldexp(1.0, bits) - 1.0;
  return static_cast<float>(is_signed ? (2.0 * v + 1.0) / scale : v / scale);
}

// The types GL takes for positions and texture coordinates.
bool coordinate_type(GLenum type) { return type == gl::SHORT || type == gl::INT || type == gl::FLOAT || type == kDouble; }

GLsizei stride_of(const VertexArrays::Array& a) {
  return a.stride != 0 ? a.stride : static_cast<GLsizei>(a.size * type_bytes(a.type));
}

// GL 2.1 table 2.5: which arrays an interleaved format enables, their sizes, the colour's type,
// the offsets (in floats, plus `colour_bytes` 4-byte colours before it) and the stride.
struct Interleaved {
  GLenum format;
  bool color, normal;
  GLint color_size, vertex_size;
  GLint texcoord_size;  // 0: none; the coordinates come first
  GLenum color_type;
  float color_at, normal_at, vertex_at, stride;  // in 4-byte units
};
constexpr Interleaved kInterleaved[] = {
    {0x2A20 /* V2F */, false, false, 0, 2, 0, gl::FLOAT, 0, 0, 0, 2},
    {0x2A21 /* V3F */, false, false, 0, 3, 0, gl::FLOAT, 0, 0, 0, 3},
    {0x2A22 /* C4UB_V2F */, true, false, 4, 2, 0, gl::UNSIGNED_BYTE, 0, 0, 1, 3},
    {0x2A23 /* C4UB_V3F */, true, false, 4, 3, 0, gl::UNSIGNED_BYTE, 0, 0, 1, 4},
    {0x2A24 /* C3F_V3F */, true, false, 3, 3, 0, gl::FLOAT, 0, 0, 3, 6},
    {0x2A25 /* N3F_V3F */, false, true, 0, 3, 0, gl::FLOAT, 0, 0, 3, 6},
    {0x2A26 /* C4F_N3F_V3F */, true, true, 4, 3, 0, gl::FLOAT, 0, 4, 7, 10},
    {0x2A27 /* T2F_V3F */, false, false, 0, 3, 2, gl::FLOAT, 0, 0, 2, 5},
    {0x2A28 /* T4F_V4F */, false, false, 0, 4, 4, gl::FLOAT, 0, 0, 4, 8},
    {0x2A29 /* T2F_C4UB_V3F */, true, false, 4, 3, 2, gl::UNSIGNED_BYTE, 2, 0, 3, 6},
    {0x2A2A /* T2F_C3F_V3F */, true, false, 3, 3, 2, gl::FLOAT, 2, 0, 5, 8},
    {0x2A2B /* T2F_N3F_V3F */, false, true, 0, 3, 2, gl::FLOAT, 0, 2, 5, 8},
    {0x2A2C /* T2F_C4F_N3F_V3F */, true, true, 4, 3, 2, gl::FLOAT, 2, 6, 9, 12},
    {0x2A2D /* T4F_C4F_N3F_V4F */, true, true, 4, 4, 4, gl::FLOAT, 4, 8, 11, 15}};

}  // namespace

void VertexArrays::EnableClientState(DisplayListApi& gl, GLenum array, bool enable) {
  switch (array) {
    case kVertexArray: vertex_.enabled = enable; return;
    case kNormalArray: normal_.enabled = enable; return;
    case kColorArray: color_.enabled = enable; return;
    case kTexCoordArray: texcoord_.enabled = enable; return;
    default: break;
  }
  if (std::find(std::begin(kUnreadArrays), std::end(kUnreadArrays), array) == std::end(kUnreadArrays))
    gl.record_error(gl::INVALID_ENUM);
}

GLboolean VertexArrays::IsEnabled(GLenum array) const {
  return array == kVertexArray     ? vertex_.enabled
         : array == kNormalArray   ? normal_.enabled
         : array == kColorArray    ? color_.enabled
         : array == kTexCoordArray ? texcoord_.enabled
                                   : false;
}

void VertexArrays::VertexPointer(DisplayListApi& gl, GLint size, GLenum type, GLsizei stride, const void* pointer,
                                 Bytes owned) {
  if (size < 2 || size > 4 || stride < 0) return gl.record_error(gl::INVALID_VALUE);
  if (!coordinate_type(type)) return gl.record_error(gl::INVALID_ENUM);
  vertex_ = {vertex_.enabled, size, type, stride, static_cast<const unsigned char*>(pointer), std::move(owned)};
}

void VertexArrays::NormalPointer(DisplayListApi& gl, GLenum type, GLsizei stride, const void* pointer, Bytes owned) {
  if (stride < 0) return gl.record_error(gl::INVALID_VALUE);
  if (type != gl::BYTE && type != gl::SHORT && type != gl::INT && type != gl::FLOAT && type != kDouble)
    return gl.record_error(gl::INVALID_ENUM);
  normal_ = {normal_.enabled, 3, type, stride, static_cast<const unsigned char*>(pointer), std::move(owned)};
}

void VertexArrays::ColorPointer(DisplayListApi& gl, GLint size, GLenum type, GLsizei stride, const void* pointer,
                                Bytes owned) {
  if (size < 3 || size > 4 || stride < 0) return gl.record_error(gl::INVALID_VALUE);
  if (type_bytes(type) == 0) return gl.record_error(gl::INVALID_ENUM);
  color_ = {color_.enabled, size, type, stride, static_cast<const unsigned char*>(pointer), std::move(owned)};
}

void VertexArrays::TexCoordPointer(DisplayListApi& gl, GLint size, GLenum type, GLsizei stride, const void* pointer,
                                   Bytes owned) {
  if (size < 1 || size > 4 || stride < 0) return gl.record_error(gl::INVALID_VALUE);
  if (!coordinate_type(type)) return gl.record_error(gl::INVALID_ENUM);
  texcoord_ = {texcoord_.enabled, size, type, stride, static_cast<const unsigned char*>(pointer), std::move(owned)};
}

void VertexArrays::InterleavedArrays(DisplayListApi& gl, GLenum format, GLsizei stride, const void* pointer,
                                     Bytes owned) {
  const auto* f = std::find_if(std::begin(kInterleaved), std::end(kInterleaved),
                               [&](const Interleaved& i) { return i.format == format; });
  if (f == std::end(kInterleaved)) return gl.record_error(gl::INVALID_ENUM);
  if (stride < 0) return gl.record_error(gl::INVALID_VALUE);
  // Offsets count floats, with each 4-byte colour (C4UB) taking the room of one float.
  const auto* base = static_cast<const unsigned char*>(pointer);
  const GLsizei s = stride != 0 ? stride : static_cast<GLsizei>(f->stride * 4);
  auto at = [&](float units) { return base ? base + static_cast<std::ptrdiff_t>(units * 4) : nullptr; };
  vertex_ = {true, f->vertex_size, gl::FLOAT, s, at(f->vertex_at), owned};
  normal_ = {f->normal, 3, gl::FLOAT, s, at(f->normal_at), owned};
  color_ = {f->color, f->color ? f->color_size : 4, f->color_type, s, at(f->color_at), owned};
  texcoord_ = {f->texcoord_size > 0, f->texcoord_size > 0 ? f->texcoord_size : 4, gl::FLOAT, s, at(0), owned};
}

void VertexArrays::PushClientAttrib(DisplayListApi& gl, GLbitfield mask) {
  if (static_cast<int>(client_stack_.size()) >= kMaxClientAttribDepth) return gl.record_error(gl::STACK_OVERFLOW);
  if (mask & kClientVertexArrayBit) client_stack_.push_back(Saved{vertex_, normal_, color_, texcoord_});
  else client_stack_.push_back(std::nullopt);
}

void VertexArrays::PopClientAttrib(DisplayListApi& gl) {
  if (client_stack_.empty()) return gl.record_error(gl::STACK_UNDERFLOW);
  if (const std::optional<Saved>& s = client_stack_.back()) {
    vertex_ = s->vertex;
    normal_ = s->normal;
    color_ = s->color;
    texcoord_ = s->texcoord;
  }
  client_stack_.pop_back();
}

std::string VertexArrays::check_extent(std::int64_t lowest, std::int64_t highest) const {
  const std::pair<const char*, const Array*> arrays[] = {
      {"vertex", &vertex_}, {"normal", &normal_}, {"colour", &color_}, {"texture coordinate", &texcoord_}};
  for (const auto& [name, a] : arrays) {
    if (!a->enabled || !a->owned) continue;
    const std::int64_t start = a->data ? a->data - a->owned->data() : 0;
    const std::int64_t last_byte = start + highest * stride_of(*a) + a->size * type_bytes(a->type);
    if (lowest < 0 || !a->data || last_byte > static_cast<std::int64_t>(a->owned->size()))
      return "reads element " + std::to_string(lowest < 0 ? lowest : highest) + " of the " + name + " array, past the " +
             std::to_string(a->owned->size()) + " bytes the script gave it";
  }
  return {};
}

void VertexArrays::element(DisplayListApi& gl, std::int64_t index, bool indexed) const {
  auto at = [&](const Array& a) { return a.data + index * stride_of(a); };
  if (normal_.enabled && normal_.data) {
    const unsigned char* p = at(normal_);
    const int b = type_bytes(normal_.type);
    const Conversion c = normal_.type == gl::FLOAT || normal_.type == kDouble ? Conversion::AsIs
                         : match_mesa_                                        ? Conversion::SignedNormalizedMesa
                                                                              : Conversion::SignedNormalized;
    gl.Normal3f(component(normal_.type, p, c), component(normal_.type, p + b, c), component(normal_.type, p + 2 * b, c));
  }
  // An element of size components, the rest as GL fills them: (0, 0, 0, 1).
  auto four = [&](const Array& a, Conversion conversion) {
    const unsigned char* p = at(a);
    const int b = type_bytes(a.type);
    std::array<float, 4> v{0, 0, 0, 1};
    for (int k = 0; k < a.size; ++k) v[k] = component(a.type, p + k * b, conversion);
    return v;
  };
  if (color_.enabled && color_.data) {
    const std::array<float, 4> c = four(color_, Conversion::ColorNormalized);
    gl.Color4f(c[0], c[1], c[2], c[3]);
  }
  if (texcoord_.enabled && texcoord_.data) {
    const std::array<float, 4> t = four(texcoord_, Conversion::AsIs);
    gl.TexCoord4f(t[0], t[1], t[2], t[3]);
  }
  if (vertex_.enabled && vertex_.data) {
    const std::array<float, 4> v = four(vertex_, Conversion::AsIs);
    if (indexed && index >= 0 && index < std::int64_t(UINT32_MAX))
      gl.IndexedVertex4f(v[0], v[1], v[2], v[3], static_cast<std::uint32_t>(index));
    else
      gl.Vertex4f(v[0], v[1], v[2], v[3]);
  }
}

bool VertexArrays::valid_draw(DisplayListApi& gl, GLenum mode, std::int64_t count) {
  if (mode > gl::POLYGON) return gl.record_error(gl::INVALID_ENUM), false;
  if (count < 0) return gl.record_error(gl::INVALID_VALUE), false;
  if (count > kMaxDrawElements) return gl.record_error(gl::OUT_OF_MEMORY), false;
  return true;
}

std::string VertexArrays::ArrayElement(DisplayListApi& gl, GLint index) {
  if (std::string e = check_extent(index, index); !e.empty()) return e;
  element(gl, index);
  return {};
}

// After glDrawArrays and glDrawElements, the current normal and colour that an enabled array
// fed are indeterminate (GL 2.1 section 2.8); Mesa keeps the ones from before the draw, and so
// does ffl. (glArrayElement sets them, as glNormal and glColor would.)
class VertexArrays::KeepCurrent {
 public:
  KeepCurrent(const VertexArrays& arrays, DisplayListApi& gl)
      : gl_(gl), normal_(arrays.normal_.enabled), color_(arrays.color_.enabled), texcoord_(arrays.texcoord_.enabled) {
    if (normal_) gl_.GetFloatv(gl::CURRENT_NORMAL, &n_[0]);
    if (color_) gl_.GetFloatv(gl::CURRENT_COLOR, &c_[0]);
    if (texcoord_) gl_.GetFloatv(kCurrentTextureCoords, &t_[0]);
  }
  ~KeepCurrent() {
    if (normal_) gl_.Normal3f(n_[0], n_[1], n_[2]);
    if (color_) gl_.Color4f(c_[0], c_[1], c_[2], c_[3]);
    if (texcoord_) gl_.TexCoord4f(t_[0], t_[1], t_[2], t_[3]);
  }

 private:
  DisplayListApi& gl_;
  bool normal_, color_, texcoord_;
  std::array<GLfloat, 4> n_{0, 0, 1, 0}, c_{1, 1, 1, 1}, t_{0, 0, 0, 1};
};

std::string VertexArrays::DrawArrays(DisplayListApi& gl, GLenum mode, GLint first, GLsizei count) {
  if (!valid_draw(gl, mode, count)) return {};
  if (first < 0) return gl.record_error(gl::INVALID_VALUE), std::string();
  if (count == 0) return {};
  if (std::string e = check_extent(first, std::int64_t(first) + count - 1); !e.empty()) return e;
  const KeepCurrent keep(*this, gl);
  gl.Begin(mode);
  for (std::int64_t i = first; i < std::int64_t(first) + count; ++i) element(gl, i);
  gl.End();
  return {};
}

std::string VertexArrays::DrawElements(DisplayListApi& gl, GLenum mode, GLsizei count, GLenum type, const void* indices,
                                       std::size_t index_bytes) {
  if (type != gl::UNSIGNED_BYTE && type != gl::UNSIGNED_SHORT && type != gl::UNSIGNED_INT)
    return gl.record_error(gl::INVALID_ENUM), std::string();
  if (!valid_draw(gl, mode, count) || count == 0) return {};
  const std::size_t width = static_cast<std::size_t>(type_bytes(type));
  if (!indices) return gl.record_error(gl::INVALID_VALUE), std::string();
  if (index_bytes != SIZE_MAX && static_cast<std::size_t>(count) * width > index_bytes)
    return "reads " + std::to_string(count) + " indices, past the " + std::to_string(index_bytes) + " bytes the script gave";
  const auto* bytes = static_cast<const unsigned char*>(indices);
  std::vector<std::int64_t> list(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < list.size(); ++i)
    list[i] = static_cast<std::int64_t>(type == gl::UNSIGNED_BYTE    ? load<std::uint8_t>(bytes + i)
                                        : type == gl::UNSIGNED_SHORT ? load<std::uint16_t>(bytes + 2 * i)
                                                                     : load<std::uint32_t>(bytes + 4 * i));
  const auto [lowest, highest] = std::minmax_element(list.begin(), list.end());
  if (std::string e = check_extent(*lowest, *highest); !e.empty()) return e;
  const KeepCurrent keep(*this, gl);
  // Mesa draws indexed quads as the triangles (0 1 3)(1 2 3) of each, where it splits other
  // quads along 0 to 2: so does ffl, while the quads are filled (lines and points outline the
  // quads themselves). Both triangles end with the quad's provoking vertex.
  GLfloat polygon_mode[2] = {GLfloat(gl::FILL), GLfloat(gl::FILL)};
  if (mode == gl::QUADS) gl.GetFloatv(gl::POLYGON_MODE, polygon_mode);
  if (mode == gl::QUADS && polygon_mode[0] == GLfloat(gl::FILL) && polygon_mode[1] == GLfloat(gl::FILL)) {
    gl.Begin(gl::TRIANGLES);
    for (std::size_t q = 0; q + 4 <= list.size(); q += 4)
      for (std::size_t k : {0, 1, 3, 1, 2, 3}) element(gl, list[q + k], true);
    gl.End();
    return {};
  }
  gl.Begin(mode);
  for (std::int64_t i : list) element(gl, i, true);
  gl.End();
  return {};
}

std::string VertexArrays::DrawRangeElements(DisplayListApi& gl, GLenum mode, GLuint start, GLuint end, GLsizei count,
                                            GLenum type, const void* indices, std::size_t index_bytes) {
  if (end < start) return gl.record_error(gl::INVALID_VALUE), std::string();
  // GL leaves indices outside [start, end] undefined; ffl draws them as glDrawElements would.
  return DrawElements(gl, mode, count, type, indices, index_bytes);
}

std::string VertexArrays::MultiDrawArrays(DisplayListApi& gl, GLenum mode, const GLint* first, const GLsizei* count,
                                          GLsizei primcount) {
  if (primcount < 0) return gl.record_error(gl::INVALID_VALUE), std::string();
  if (primcount > 0 && (!first || !count)) return gl.record_error(gl::INVALID_VALUE), std::string();
  for (GLsizei i = 0; i < primcount; ++i)
    if (std::string e = DrawArrays(gl, mode, first[i], count[i]); !e.empty()) return e;
  return {};
}

}  // namespace ffl

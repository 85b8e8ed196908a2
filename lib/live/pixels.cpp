#include "live/pixels.h"

#include <GL/glext.h>

#include <algorithm>

#include "live/driver.h"

namespace ffl::live {
namespace {

constexpr GLenum kUnpackNames[] = {GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS,
                                   GL_UNPACK_SKIP_PIXELS, GL_UNPACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES};

std::size_t checked_alignment(GLint a) { return a == 1 || a == 2 || a == 8 ? static_cast<std::size_t>(a) : 4; }

// Components per pixel group (GL 2.1 table 3.3), 0 for a format it does not know.
std::size_t components(GLenum format) {
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED_INTEGER: case GL_GREEN_INTEGER:
    case GL_BLUE_INTEGER: case GL_ALPHA_INTEGER:
      return 1;
    case GL_LUMINANCE_ALPHA: case GL_RG: case GL_RG_INTEGER: case GL_DEPTH_STENCIL:
      return 2;
    case GL_RGB: case GL_BGR: case GL_RGB_INTEGER: case GL_BGR_INTEGER:
      return 3;
    case GL_RGBA: case GL_BGRA: case GL_RGBA_INTEGER: case GL_BGRA_INTEGER: case GL_ABGR_EXT:
      return 4;
    default:
      return 0;
  }
}

// Bytes of one element (GL 2.1 table 3.5), and whether the type packs a whole group into it
// (table 3.8). 0 for a type it does not know, GL_BITMAP among them.
struct ElementType {
  std::size_t bytes = 0;
  bool packed = false;
};
ElementType element_type(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return {1, false};
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT: return {2, false};
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return {4, false};
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return {1, true};
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return {2, true};
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV: case GL_UNSIGNED_INT_24_8: case GL_UNSIGNED_INT_10F_11F_11F_REV:
    case GL_UNSIGNED_INT_5_9_9_9_REV:
      return {4, true};
    default:
      return {};
  }
}

}  // namespace

UnpackState driver_unpack() {
  UnpackState u;
  GLint* fields[] = {&u.alignment, &u.row_length, &u.skip_rows, &u.skip_pixels, &u.lsb_first, &u.swap_bytes};
  if (const auto get = driver().GetIntegerv)
    for (std::size_t i = 0; i < std::size(kUnpackNames); ++i) get(kUnpackNames[i], fields[i]);
  return u;
}

void set_driver_unpack(const UnpackState& u) {
  const GLint values[] = {u.alignment, u.row_length, u.skip_rows, u.skip_pixels, u.lsb_first, u.swap_bytes};
  if (const auto store = driver().PixelStorei)
    for (std::size_t i = 0; i < std::size(kUnpackNames); ++i) store(kUnpackNames[i], values[i]);
}

bool unpack_buffer_bound() {
  GLint buffer = 0;
  if (const auto get = driver().GetIntegerv) get(GL_PIXEL_UNPACK_BUFFER_BINDING, &buffer);
  return buffer != 0;
}

std::vector<GLubyte> tight_bitmap(GLsizei width, GLsizei height, const GLubyte* bitmap, const UnpackState& u) {
  const std::size_t row_bytes = (static_cast<std::size_t>(width) + 7) / 8;
  std::vector<GLubyte> out(row_bytes * static_cast<std::size_t>(height), 0);
  if (!bitmap || width <= 0 || height <= 0) return out;
  const std::size_t pixels = static_cast<std::size_t>(u.row_length > 0 ? u.row_length : width);
  const std::size_t align = checked_alignment(u.alignment);
  const std::size_t stride = (pixels + 8 * align - 1) / (8 * align) * align;  // bytes a source row
  for (std::size_t r = 0; r < static_cast<std::size_t>(height); ++r)
    for (std::size_t c = 0; c < static_cast<std::size_t>(width); ++c) {
      const std::size_t bit = static_cast<std::size_t>(u.skip_pixels) + c;
      const GLubyte byte = bitmap[(static_cast<std::size_t>(u.skip_rows) + r) * stride + bit / 8];
      const bool on = u.lsb_first ? (byte >> (bit % 8)) & 1 : (byte >> (7 - bit % 8)) & 1;
      if (on) out[r * row_bytes + c / 8] |= static_cast<GLubyte>(0x80 >> (c % 8));
    }
  return out;
}

std::optional<std::vector<GLubyte>> tight_image(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                                const void* pixels, const UnpackState& u) {
  const ElementType e = element_type(type);
  const std::size_t n = e.packed ? 1 : components(format);
  if (e.bytes == 0 || components(format) == 0) return std::nullopt;
  if (!pixels || width <= 0 || height <= 0) return std::vector<GLubyte>{};
  // GL 2.1 section 3.6.4: a row holds l groups of n elements of s bytes, padded to a multiple
  // of the alignment a when s < a; the image starts skip_rows rows and skip_pixels groups in.
  const std::size_t s = e.bytes, a = checked_alignment(u.alignment);
  const std::size_t l = static_cast<std::size_t>(u.row_length > 0 ? u.row_length : width);
  const std::size_t k = s >= a ? n * l : a / s * ((s * n * l + a - 1) / a);  // elements a row
  const std::size_t row_bytes = static_cast<std::size_t>(width) * n * s;
  const auto* source = static_cast<const GLubyte*>(pixels) +
                       (static_cast<std::size_t>(u.skip_rows) * k + static_cast<std::size_t>(u.skip_pixels) * n) * s;
  std::vector<GLubyte> out(row_bytes * static_cast<std::size_t>(height));
  for (std::size_t r = 0; r < static_cast<std::size_t>(height); ++r)
    std::copy_n(source + r * k * s, row_bytes, out.begin() + static_cast<std::ptrdiff_t>(r * row_bytes));
  if (u.swap_bytes && s > 1)
    for (std::size_t i = 0; i + s <= out.size(); i += s) std::reverse(out.begin() + static_cast<std::ptrdiff_t>(i),
                                                                      out.begin() + static_cast<std::ptrdiff_t>(i + s));
  return out;
}

}  // namespace ffl::live

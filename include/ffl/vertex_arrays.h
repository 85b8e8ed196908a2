// State stage: client-side vertex arrays (GL 2.1 section 2.8). The array enables and pointers
// are client state, never compiled into a display list; a draw reads the arrays and issues what
// GL defines it as, glBegin, then glNormal/glColor/glVertex per element, then glEnd, into the
// display-list layer, so a draw inside a list is compiled with its data copied, as GL says.
// Texture unit 0's coordinate array is read as glTexCoord would give them, for the live libGL
// to draw; index, edge-flag, fog and secondary-colour arrays are accepted and not read: nothing
// ffl lights depends on them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ffl/gl_enums.h"

namespace ffl {

class DisplayListApi;

class VertexArrays {
 public:
  // glPushClientAttrib's stack depth (GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, Mesa's 16).
  static constexpr int kMaxClientAttribDepth = 16;
  // A draw of more elements than this is GL_OUT_OF_MEMORY: every element becomes a vertex that
  // ffl keeps.
  static constexpr std::int64_t kMaxDrawElements = std::int64_t(1) << 26;

  struct Array {
    bool enabled = false;
    GLint size = 4;
    GLenum type = gl::FLOAT;
    GLsizei stride = 0;
    const unsigned char* data = nullptr;
    // Scripts: the bytes the script gave, owned here, so that a read past them is an error;
    // the C API: unknown (the caller's memory), nullptr. `data` may start inside them.
    std::shared_ptr<const std::vector<unsigned char>> owned;
  };

  using Bytes = std::shared_ptr<const std::vector<unsigned char>>;

  // --- GL's calls. Errors go to `gl` (GL_INVALID_ENUM, GL_INVALID_VALUE, ...). A script passes
  // its bytes as `owned` (the pointer is owned->data() then), so that reads past them are
  // errors; the C API passes the caller's pointer alone. ---
  void EnableClientState(DisplayListApi& gl, GLenum array, bool enable);
  void VertexPointer(DisplayListApi& gl, GLint size, GLenum type, GLsizei stride, const void* pointer, Bytes owned = {});
  void NormalPointer(DisplayListApi& gl, GLenum type, GLsizei stride, const void* pointer, Bytes owned = {});
  void ColorPointer(DisplayListApi& gl, GLint size, GLenum type, GLsizei stride, const void* pointer, Bytes owned = {});
  void TexCoordPointer(DisplayListApi& gl, GLint size, GLenum type, GLsizei stride, const void* pointer, Bytes owned = {});
  void InterleavedArrays(DisplayListApi& gl, GLenum format, GLsizei stride, const void* pointer, Bytes owned = {});
  void PushClientAttrib(DisplayListApi& gl, GLbitfield mask);
  void PopClientAttrib(DisplayListApi& gl);
  GLboolean IsEnabled(GLenum array) const;  // for the four arrays read; false otherwise

  // The draws: each returns an error message when it would read past bytes a script gave (then
  // nothing is drawn), or empty.
  std::string ArrayElement(DisplayListApi& gl, GLint index);
  std::string DrawArrays(DisplayListApi& gl, GLenum mode, GLint first, GLsizei count);
  std::string DrawElements(DisplayListApi& gl, GLenum mode, GLsizei count, GLenum type, const void* indices,
                           std::size_t index_bytes = SIZE_MAX);
  std::string DrawRangeElements(DisplayListApi& gl, GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                const void* indices, std::size_t index_bytes = SIZE_MAX);
  std::string MultiDrawArrays(DisplayListApi& gl, GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount);

  // Converts signed integer normal arrays as Mesa does (docs/MESA_DIFFERENCES.md, case 7).
  void set_match_mesa(bool on) { match_mesa_ = on; }

 private:
  class KeepCurrent;
  // Checks that elements [lowest, highest] of every enabled array lie in the bytes a script
  // gave; empty when they do or when the extent is the caller's.
  std::string check_extent(std::int64_t lowest, std::int64_t highest) const;
  // `indexed`: glDrawElements's, whose vertices name their element (GlApi::IndexedVertex4f).
  void element(DisplayListApi& gl, std::int64_t index, bool indexed = false) const;
  bool valid_draw(DisplayListApi& gl, GLenum mode, std::int64_t count);

  Array vertex_, normal_, color_, texcoord_;
  struct Saved {
    Array vertex, normal, color, texcoord;
  };
  std::vector<std::optional<Saved>> client_stack_;  // nullopt: a push without the array bit
  bool match_mesa_ = false;
};

}  // namespace ffl

// Client pixel data that a display list keeps: GL unpacks a glBitmap, glDrawPixels or
// glTexImage's pixels when the call is compiled, under the pixel-store state of that moment
// (GL 2.1 sections 3.6.4 and 5.4). The live libGL copies them then into tight rows, and when the
// list runs hands them to the driver under a tight layout, putting the program's own back after.
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace ffl::live {

// The unpacking state that lays out client pixels (GL 2.1 table 6.26, less the 3D images').
struct UnpackState {
  GLint alignment = 4, row_length = 0, skip_rows = 0, skip_pixels = 0, lsb_first = 0, swap_bytes = 0;
};
UnpackState driver_unpack();
void set_driver_unpack(const UnpackState& u);
// Rows of whole bytes, no skips, no swapping: the layout the copies below are in.
inline UnpackState tight_unpack() { return {1, 0, 0, 0, 0, 0}; }

// A bitmap's rows as `u` lays them out in `bitmap`, repacked whole bytes a row, high bit first.
std::vector<GLubyte> tight_bitmap(GLsizei width, GLsizei height, const GLubyte* bitmap, const UnpackState& u);
// A width x height image of `format` and `type` as `u` lays it out in `pixels`, its rows copied
// tight and its elements byte-swapped where GL_UNPACK_SWAP_BYTES says. Nullopt for a format or
// type it does not know (GL_BITMAP among them): such a call runs when compiled, as before.
// Null pixels give an empty copy.
std::optional<std::vector<GLubyte>> tight_image(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                                const void* pixels, const UnpackState& u);

// True when a pixel unpack buffer is bound: the pointer is an offset into it, not client memory.
bool unpack_buffer_bound();

// Runs `call` with the driver's unpacking tight, then puts the program's back.
template <class Call>
void with_tight_unpack(Call call) {
  const UnpackState program = driver_unpack();
  set_driver_unpack(tight_unpack());
  call();
  set_driver_unpack(program);
}

}  // namespace ffl::live

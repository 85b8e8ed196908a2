// Shared by the fuzz targets that make GL calls: fuzz input bytes read as GL arguments, with
// valid and invalid enums, NaN, Inf, huge and tiny values, and raw float bit patterns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "ffl/gl_enums.h"

namespace ffl::fuzz {

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  bool empty() const { return i_ >= n_; }
  std::uint8_t byte() { return i_ < n_ ? d_[i_++] : 0; }
  ffl::GLenum enumeration() {
    static constexpr ffl::GLenum kEnums[] = {
        ffl::gl::LIGHTING, ffl::gl::LIGHT0, ffl::gl::LIGHT0 + 7, ffl::gl::LIGHT0 + 8, ffl::gl::NORMALIZE,
        ffl::gl::RESCALE_NORMAL, ffl::gl::COLOR_MATERIAL, ffl::gl::AMBIENT, ffl::gl::DIFFUSE, ffl::gl::SPECULAR,
        ffl::gl::POSITION, ffl::gl::SPOT_DIRECTION, ffl::gl::SPOT_EXPONENT, ffl::gl::SPOT_CUTOFF,
        ffl::gl::CONSTANT_ATTENUATION, ffl::gl::LINEAR_ATTENUATION, ffl::gl::QUADRATIC_ATTENUATION,
        ffl::gl::EMISSION, ffl::gl::SHININESS, ffl::gl::AMBIENT_AND_DIFFUSE, ffl::gl::COLOR_INDEXES,
        ffl::gl::FRONT, ffl::gl::BACK, ffl::gl::FRONT_AND_BACK, ffl::gl::LIGHT_MODEL_LOCAL_VIEWER,
        ffl::gl::LIGHT_MODEL_TWO_SIDE, ffl::gl::LIGHT_MODEL_AMBIENT, ffl::gl::LIGHT_MODEL_COLOR_CONTROL,
        ffl::gl::SINGLE_COLOR, ffl::gl::SEPARATE_SPECULAR_COLOR, ffl::gl::FLAT, ffl::gl::SMOOTH, ffl::gl::CW,
        ffl::gl::CCW, ffl::gl::MODELVIEW, ffl::gl::PROJECTION, ffl::gl::TEXTURE, ffl::gl::TRIANGLES,
        ffl::gl::POLYGON + 1, ffl::gl::MODELVIEW_MATRIX, ffl::gl::MAX_LIGHTS, 0, 0xFFFFFFFFu};
    const std::uint8_t b = byte();
    return b < 200 ? kEnums[b % (sizeof kEnums / sizeof kEnums[0])] : (ffl::GLenum(b) << 8 | byte());
  }
  float number() {
    const std::uint8_t b = byte();
    switch (b % 16) {
      case 0: return std::numeric_limits<float>::quiet_NaN();
      case 1: return std::numeric_limits<float>::infinity();
      case 2: return -std::numeric_limits<float>::infinity();
      case 3: return 1e30f;
      case 4: return -1e30f;
      case 5: return 1e-30f;
      case 6: {
        std::uint32_t bits = 0;
        for (int k = 0; k < 4; ++k) bits = bits << 8 | byte();
        float f;
        std::memcpy(&f, &bits, 4);
        return f;
      }
      default: return static_cast<float>(static_cast<int>(byte()) - 64) * 0.125f * static_cast<float>(b % 16);
    }
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_ = 0;
};

}  // namespace ffl::fuzz

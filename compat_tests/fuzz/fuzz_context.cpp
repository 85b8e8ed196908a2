// Fuzz target: random sequences of GL-shaped calls on ffl::Context, with arguments drawn from
// valid and invalid enums, null pointers, NaN, Inf and huge values. Checks GL's rule at every
// step: a call that raises an error leaves everything as it was.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include "ffl/context.h"
#include "fuzz_bytes.h"

namespace {

// Everything a call may change, compared bit for bit (NaN included).
struct Snapshot {
  ffl::LightingState state;
  glm::mat4 modelview, projection;
  glm::vec3 normal;
  glm::vec4 color;
  std::array<int, 3> depths;

  explicit Snapshot(const ffl::Context& c)
      : state(c.state()), modelview(c.modelview()), projection(c.projection()), normal(c.current_normal()),
        color(c.current_color()), depths(c.stack_depths()) {}
};

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool same(const ffl::Light& a, const ffl::Light& b) {
  return same_bits(a.ambient, b.ambient) && same_bits(a.diffuse, b.diffuse) && same_bits(a.specular, b.specular) &&
         same_bits(a.position, b.position) && same_bits(a.spot_direction, b.spot_direction) &&
         same_bits(a.spot_exponent, b.spot_exponent) && same_bits(a.spot_cutoff, b.spot_cutoff) &&
         same_bits(a.constant_attenuation, b.constant_attenuation) &&
         same_bits(a.linear_attenuation, b.linear_attenuation) &&
         same_bits(a.quadratic_attenuation, b.quadratic_attenuation) && a.enabled == b.enabled;
}
bool same(const ffl::Material& a, const ffl::Material& b) {
  return same_bits(a.ambient, b.ambient) && same_bits(a.diffuse, b.diffuse) && same_bits(a.specular, b.specular) &&
         same_bits(a.emission, b.emission) && same_bits(a.shininess, b.shininess) &&
         same_bits(a.color_indexes, b.color_indexes);
}
bool same(const Snapshot& a, const Snapshot& b) {
  const ffl::LightingState &s = a.state, &t = b.state;
  if (s.lights.size() != t.lights.size()) return false;
  for (std::size_t i = 0; i < s.lights.size(); ++i)
    if (!same(s.lights[i], t.lights[i])) return false;
  return same(s.front, t.front) && same(s.back, t.back) && same_bits(s.model.ambient, t.model.ambient) &&
         s.model.local_viewer == t.model.local_viewer && s.model.two_side == t.model.two_side &&
         s.model.separate_specular == t.model.separate_specular && s.color_material == t.color_material &&
         s.lighting == t.lighting && s.normalize == t.normalize && s.rescale_normal == t.rescale_normal &&
         s.shade_model == t.shade_model && s.front_face == t.front_face && same_bits(a.modelview, b.modelview) &&
         same_bits(a.projection, b.projection) && same_bits(a.normal, b.normal) && same_bits(a.color, b.color) &&
         a.depths == b.depths;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ffl::fuzz::Bytes in(data, size);
  ffl::Context c(ffl::ContextLimits{.max_lights = 1 + in.byte() % 12});
  for (int step = 0; step < 256 && !in.empty(); ++step) {
    const std::uint8_t op = in.byte();
    const bool null = in.byte() % 8 == 0;  // a null pointer now and then
    float v[16];
    for (float& x : v) x = in.number();
    ffl::GLint iv[4];
    for (ffl::GLint& x : iv) x = static_cast<ffl::GLint>(in.byte()) * (in.byte() % 2 ? 1 : -1) << (in.byte() % 24);
    double dv[16];
    for (int k = 0; k < 16; ++k) dv[k] = v[k];
    const ffl::GLenum a = in.enumeration(), b = in.enumeration();
    float out[16];
    ffl::GLint iout[16];
    const Snapshot before(c);
    switch (op % 42) {
      case 0: c.Enable(a); break;
      case 1: c.Disable(a); break;
      case 2: c.Lightf(a, b, v[0]); break;
      case 3: c.Lighti(a, b, iv[0]); break;
      case 4: c.Lightfv(a, b, null ? nullptr : v); break;
      case 5: c.Lightiv(a, b, null ? nullptr : iv); break;
      case 6: c.Materialf(a, b, v[0]); break;
      case 7: c.Materiali(a, b, iv[0]); break;
      case 8: c.Materialfv(a, b, null ? nullptr : v); break;
      case 9: c.Materialiv(a, b, null ? nullptr : iv); break;
      case 10: c.LightModelf(a, v[0]); break;
      case 11: c.LightModeli(a, iv[0]); break;
      case 12: c.LightModelfv(a, null ? nullptr : v); break;
      case 13: c.LightModeliv(a, null ? nullptr : iv); break;
      case 14: c.ColorMaterial(a, b); break;
      case 15: c.ShadeModel(a); break;
      case 16: c.FrontFace(a); break;
      case 17: c.MatrixMode(a); break;
      case 18: c.LoadIdentity(); break;
      case 19: c.LoadMatrixf(null ? nullptr : v); break;
      case 20: c.LoadMatrixd(null ? nullptr : dv); break;
      case 21: c.MultMatrixf(null ? nullptr : v); break;
      case 22: c.MultMatrixd(null ? nullptr : dv); break;
      case 23: c.PushMatrix(); break;
      case 24: c.PopMatrix(); break;
      case 25: c.Translatef(v[0], v[1], v[2]); break;
      case 26: c.Rotatef(v[0], v[1], v[2], v[3]); break;
      case 27: c.Scalef(v[0], v[1], v[2]); break;
      case 28: c.Frustum(dv[0], dv[1], dv[2], dv[3], dv[4], dv[5]); break;
      case 29: c.Ortho(dv[0], dv[1], dv[2], dv[3], dv[4], dv[5]); break;
      case 30: c.Begin(a); break;
      case 31: c.End(); break;
      case 32: c.Vertex4f(v[0], v[1], v[2], v[3]); break;
      case 33: c.Normal3f(v[0], v[1], v[2]); break;
      case 34: c.Color4f(v[0], v[1], v[2], v[3]); break;
      case 35: c.GetLightfv(a, b, null ? nullptr : out); break;
      case 36: c.GetMaterialiv(a, b, null ? nullptr : iout); break;
      case 37: c.GetFloatv(a, null ? nullptr : out); break;
      case 38: c.GetIntegerv(a, null ? nullptr : iout); break;
      case 39: (void)c.IsEnabled(a); break;
      case 40: c.PushAttrib(a); break;
      case 41: c.PopAttrib(); break;
    }
    const ffl::GLenum error = c.GetError();
    if (error != ffl::gl::NO_ERROR && !same(before, Snapshot(c))) {
      std::fprintf(stderr, "call %d (case %d, args 0x%X 0x%X) raised %s and changed the state\n", step, op % 40, a, b,
                   ffl::enum_name(error).c_str());
      __builtin_trap();
    }
  }
  return 0;
}

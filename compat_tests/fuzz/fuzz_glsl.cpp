// Fuzz target: the GLSL generator on random keys and options, and the uniform upload on random
// states. Checks what must hold for any key: one #version line first, balanced braces, every
// declared uniform used, and an upload that stays inside each declared array.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "ffl/glsl.h"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t byte() { return i_ < n_ ? d_[i_++] : 0; }
  bool bit() { return byte() & 1; }
  float number() {
    std::uint32_t bits = 0;
    for (int k = 0; k < 4; ++k) bits = bits << 8 | byte();
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_ = 0;
};

void check_source(const std::string& s, const std::vector<ffl::UniformSlot>& slots) {
  if (s.rfind("#version ", 0) != 0) __builtin_trap();
  long depth = 0;
  for (char c : s) {
    depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    if (depth < 0) __builtin_trap();
  }
  if (depth != 0) __builtin_trap();
  for (const ffl::UniformSlot& u : slots) {
    const std::size_t decl = s.find(" " + u.name + (u.count ? "[" : ";"));
    if (decl == std::string::npos) continue;  // declared in the other stage
    if (s.find(u.name, decl + u.name.size() + 1) == std::string::npos) __builtin_trap();  // declared, never read
  }
}

// Records each upload and checks its count against the declaration.
const std::vector<ffl::UniformSlot>* g_slots = nullptr;
int location_of(unsigned, const char* name) {
  for (std::size_t k = 0; k < g_slots->size(); ++k)
    if ((*g_slots)[k].name + ((*g_slots)[k].count ? "[0]" : "") == name) return static_cast<int>(k);
  __builtin_trap();
}
void check_count(int location, int count) {
  if (count != std::max((*g_slots)[static_cast<std::size_t>(location)].count, 1)) __builtin_trap();
}
void upload_i(int l, int n, const int* v) { check_count(l, n); volatile int x = v[n - 1]; (void)x; }
void upload_f(int l, int n, const float* v) { check_count(l, n); volatile float x = v[n - 1]; (void)x; }
void upload_f3(int l, int n, const float* v) { check_count(l, n); volatile float x = v[3 * n - 1]; (void)x; }
void upload_f4(int l, int n, const float* v) { check_count(l, n); volatile float x = v[4 * n - 1]; (void)x; }
void upload_m3(int l, int n, unsigned char, const float* v) { check_count(l, n); volatile float x = v[9 * n - 1]; (void)x; }
void upload_m4(int l, int n, unsigned char, const float* v) { check_count(l, n); volatile float x = v[16 * n - 1]; (void)x; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  ffl::LightingState s(1 + in.byte() % 16);
  s.lighting = in.bit();
  s.normalize = in.bit();
  s.rescale_normal = in.bit();
  s.model.two_side = in.bit();
  s.model.local_viewer = in.bit();
  s.model.separate_specular = in.bit();
  s.color_material.enabled = in.bit();
  static const ffl::GLenum kFaces[] = {ffl::gl::FRONT, ffl::gl::BACK, ffl::gl::FRONT_AND_BACK};
  static const ffl::GLenum kModes[] = {ffl::gl::EMISSION, ffl::gl::AMBIENT, ffl::gl::DIFFUSE, ffl::gl::SPECULAR,
                                       ffl::gl::AMBIENT_AND_DIFFUSE};
  s.color_material.face = kFaces[in.byte() % 3];
  s.color_material.mode = kModes[in.byte() % 5];
  for (ffl::Material* m : {&s.front, &s.back}) {
    m->specular = glm::vec4(in.bit() ? in.number() : 0.0f);
    m->shininess = in.number();
  }
  for (ffl::Light& l : s.lights) {
    l.enabled = in.bit();
    l.position = {in.number(), in.number(), in.number(), in.bit() ? 0.0f : in.number()};
    l.spot_cutoff = in.bit() ? 180.0f : in.number();
    l.linear_attenuation = in.bit() ? 0.0f : in.number();
    l.specular = glm::vec4(in.bit() ? 0.0f : 1.0f);
    l.ambient = glm::vec4(in.bit() ? 0.0f : in.number());
  }
  ffl::GlslOptions o;
  o.dialect = static_cast<ffl::GlslDialect>(in.byte() % 3);
  o.mode = in.bit() ? ffl::LightingMode::PerFragment : ffl::LightingMode::PerVertex;
  o.uber = in.bit();
  o.max_lights = 1 + in.byte() % 16;
  const ffl::ShadingKey key = ffl::make_key(s);
  const ffl::GlslProgram p = ffl::generate_glsl(key, o);
  check_source(p.vertex, p.uniforms);
  check_source(p.fragment, p.uniforms);

  glm::mat4 mv(1.0f);
  for (int k = 0; k < 16; ++k) mv[k / 4][k % 4] = in.bit() ? in.number() : mv[k / 4][k % 4];
  const ffl::GlslUniforms u = ffl::make_uniforms(s, key, mv, glm::mat4(1.0f), o);
  g_slots = &p.uniforms;
  ffl::GlUniformFunctions gl;
  gl.GetUniformLocation = location_of;
  gl.Uniform1iv = upload_i;
  gl.Uniform1fv = upload_f;
  gl.Uniform3fv = upload_f3;
  gl.Uniform4fv = upload_f4;
  gl.UniformMatrix3fv = upload_m3;
  gl.UniformMatrix4fv = upload_m4;
  ffl::upload_uniforms(gl, 1, p, u);
  return 0;
}

// Key stage: ShadingKey from LightingState. A term is dropped only where the state makes it
// zero on every face that is lit; colour material makes the tracked parameter variable.
#include "ffl/key.h"

namespace ffl {
namespace {

bool nonzero_rgb(const glm::vec4& c) { return c.r != 0.0f || c.g != 0.0f || c.b != 0.0f; }

}  // namespace

bool ShadingKey::any_specular() const {
  for (const LightKey& l : lights)
    if (l.specular) return true;
  return false;
}

ShadingKey make_key(const LightingState& s) {
  ShadingKey k;
  make_key(s, k);
  return k;
}

void make_key(const LightingState& s, ShadingKey& k) {
  k.lights.clear();  // keeps its storage: a key made again for the next state allocates nothing
  k.two_side = k.local_viewer = k.separate_specular = k.normalize = k.rescale_normal = false;
  k.color_material[0] = k.color_material[1] = ColorMaterialKey{};
  k.lighting = s.lighting;
  k.flat = s.shade_model == gl::FLAT;
  if (!s.lighting) return;
  k.two_side = s.model.two_side;
  k.local_viewer = s.model.local_viewer;
  k.separate_specular = s.model.separate_specular;
  k.normalize = s.normalize;
  k.rescale_normal = s.rescale_normal && !s.normalize;
  const int faces = k.two_side ? 2 : 1;
  for (int f = 0; f < faces; ++f) {
    const ColorMaterialTargets t = color_material_targets(s.color_material, f == 1);
    k.color_material[f] = {t.emission, t.ambient, t.diffuse, t.specular};
  }
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const Light& light = s.lights[i];
    if (!light.enabled) continue;
    LightKey l;
    l.index = static_cast<std::uint8_t>(i);
    l.positional = light.position.w != 0.0f;
    l.spot = light.spot_cutoff != 180.0f;
    l.attenuated = l.positional && (light.constant_attenuation != 1.0f || light.linear_attenuation != 0.0f ||
                                    light.quadratic_attenuation != 0.0f);
    for (int f = 0; f < faces; ++f) {
      const Material& m = s.material(f == 1);
      const ColorMaterialKey& cm = k.color_material[f];
      l.ambient |= nonzero_rgb(light.ambient) && (cm.ambient || nonzero_rgb(m.ambient));
      l.diffuse |= nonzero_rgb(light.diffuse) && (cm.diffuse || nonzero_rgb(m.diffuse));
      l.specular |= nonzero_rgb(light.specular) && (cm.specular || nonzero_rgb(m.specular));
    }
    k.lights.push_back(l);
  }
}

std::vector<std::uint64_t> ShadingKey::words() const {
  auto cm_bits = [](const ColorMaterialKey& c) {
    return std::uint64_t(c.emission) | std::uint64_t(c.ambient) << 1 | std::uint64_t(c.diffuse) << 2 |
           std::uint64_t(c.specular) << 3;
  };
  std::vector<std::uint64_t> w;
  w.push_back(std::uint64_t(lighting) | std::uint64_t(two_side) << 1 | std::uint64_t(local_viewer) << 2 |
              std::uint64_t(separate_specular) << 3 | std::uint64_t(normalize) << 4 |
              std::uint64_t(rescale_normal) << 5 | cm_bits(color_material[0]) << 6 | cm_bits(color_material[1]) << 10 |
              std::uint64_t(flat) << 14 | std::uint64_t(lights.size()) << 16);
  for (const LightKey& l : lights)
    w.push_back(std::uint64_t(l.index) | std::uint64_t(l.positional) << 16 | std::uint64_t(l.spot) << 17 |
                std::uint64_t(l.attenuated) << 18 | std::uint64_t(l.ambient) << 19 | std::uint64_t(l.diffuse) << 20 |
                std::uint64_t(l.specular) << 21);
  return w;
}

size_t ShadingKeyHash::operator()(const ShadingKey& key) const {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a over the key's words
  for (std::uint64_t w : key.words()) {
    h ^= w;
    h *= 0x100000001b3ull;
  }
  return static_cast<size_t>(h);
}

std::string to_string(const ShadingKey& k) {
  if (!k.lighting) return k.flat ? "lighting off flat" : "lighting off";
  std::string s;
  auto flag = [&](bool on, const char* name) {
    if (on) s += std::string(s.empty() ? "" : " ") + name;
  };
  flag(k.two_side, "two_side");
  flag(k.local_viewer, "local_viewer");
  flag(k.separate_specular, "separate_specular");
  flag(k.normalize, "normalize");
  flag(k.rescale_normal, "rescale_normal");
  flag(k.flat, "flat");
  for (int f = 0; f < 2; ++f) {
    const ColorMaterialKey& c = k.color_material[f];
    if (!c.any()) continue;
    s += std::string(s.empty() ? "" : " ") + (f ? "cm_back=" : "cm_front=") + (c.emission ? "e" : "") +
         (c.ambient ? "a" : "") + (c.diffuse ? "d" : "") + (c.specular ? "s" : "");
  }
  if (k.lights.empty()) s += std::string(s.empty() ? "" : " ") + "no lights";
  for (const LightKey& l : k.lights) {
    s += std::string(s.empty() ? "" : " ") + "light" + std::to_string(l.index) + "(" +
         (l.positional ? "positional" : "directional");
    if (l.spot) s += ",spot";
    if (l.attenuated) s += ",attenuated";
    if (!l.ambient) s += ",no_ambient";
    if (!l.diffuse) s += ",no_diffuse";
    if (!l.specular) s += ",no_specular";
    s += ")";
  }
  return s;
}

}  // namespace ffl

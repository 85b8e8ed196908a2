// GLSL stage: GL's texture environments for unit 0 (texture_env.h).
#include "texture_env.h"

namespace ffl {

std::vector<std::string> texture_env_statements(TextureEnv env, TextureBase base, const std::string& color, const std::string& texel) {
  const std::string& c = color;
  const std::string& t = texel;
  // Whether the texture has colour components and an alpha of its own.
  const bool colour = base != TextureBase::Alpha;
  const bool alpha = base == TextureBase::Rgba || base == TextureBase::Alpha || base == TextureBase::LuminanceAlpha ||
                     base == TextureBase::Intensity;
  switch (env) {
    case TextureEnv::Modulate:
      // Cv = Cf Ct, Av = Af At; an alpha texture keeps Cf, and a missing alpha samples as 1.
      if (!colour) return {c + ".a *= " + t + ".a;"};
      return {c + " *= " + t + ";"};
    case TextureEnv::Replace: {
      // Cv = Ct where the texture has colour, Av = At where it has alpha; the fragment's otherwise.
      if (colour && alpha) return {c + " = " + t + ";"};
      if (colour) return {c + ".rgb = " + t + ".rgb;"};
      return {c + ".a = " + t + ".a;"};
    }
    case TextureEnv::Decal:
      // RGB: Cv = Ct; RGBA: Cv = Cf (1 - At) + Ct At; Av = Af (an RGB texel's alpha is 1).
      if (base != TextureBase::Rgb && base != TextureBase::Rgba) return {};
      return {c + ".rgb = mix(" + c + ".rgb, " + t + ".rgb, " + t + ".a);"};
    case TextureEnv::Add:
      // Cv = Cf + Ct, clamped; Av = Af At, but for intensity, Af + It.
      if (base == TextureBase::Intensity) return {c + " = min(" + c + " + " + t + ", 1.0);"};
      return {c + ".rgb = min(" + c + ".rgb + " + t + ".rgb, 1.0);", c + ".a *= " + t + ".a;"};
  }
  return {};
}

}  // namespace ffl

// GLSL stage: glTexGen's coordinates in a vertex shader (texture_generation.h).
#include "texture_generation.h"

#include <algorithm>

namespace ffl {

namespace {

bool any_of(const UnitTexGen& g, std::initializer_list<TexGen> modes) {
  return std::any_of(g.begin(), g.end(), [&](TexGen m) { return std::find(modes.begin(), modes.end(), m) != modes.end(); });
}

bool generates_any(const UnitTexGen& g) {
  return any_of(g, {TexGen::ObjectLinear, TexGen::EyeLinear, TexGen::SphereMap, TexGen::ReflectionMap, TexGen::NormalMap});
}

}  // namespace

bool generation_reads_eye(const UnitTexGen& g) { return any_of(g, {TexGen::EyeLinear, TexGen::SphereMap, TexGen::ReflectionMap}); }
bool generation_reads_normal(const UnitTexGen& g) { return any_of(g, {TexGen::SphereMap, TexGen::ReflectionMap, TexGen::NormalMap}); }

std::string generated_coordinate(int unit, const UnitTexGen& g, const std::string& coordinate, const std::string& object,
                                 const std::string& eye, const std::string& normal, std::vector<std::string>& statements) {
  if (!generates_any(g)) return coordinate;
  const std::string u = std::to_string(unit);
  const std::string name = "ffl_tc" + u;
  statements.push_back("vec4 " + name + " = " + coordinate + ";");
  // r = u - 2 n (n . u), u the unit vector from the eye to the vertex: GLSL's reflect.
  const bool sphere = std::find(g.begin(), g.end(), TexGen::SphereMap) != g.end();
  if (sphere || std::find(g.begin(), g.end(), TexGen::ReflectionMap) != g.end())
    statements.push_back("vec3 " + name + "_r = reflect(normalize(" + eye + ".xyz), " + normal + ");");
  // The sphere map's m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2); s = rx / m + 1/2, t = ry / m + 1/2.
  if (sphere)
    statements.push_back("float " + name + "_m = 2.0 * sqrt(" + name + "_r.x * " + name + "_r.x + " + name + "_r.y * " + name +
                  "_r.y + (" + name + "_r.z + 1.0) * (" + name + "_r.z + 1.0));");
  static const char* const kComponent[4] = {"s", "t", "p", "q"};  // GLSL's r is the colour's
  static const char* const kPlane[4] = {"S", "T", "R", "Q"};
  static const char* const kAxis[4] = {"x", "y", "z", "w"};
  for (int c = 0; c < 4; ++c) {
    const std::string target = name + "." + kComponent[c] + " = ";
    const std::string plane = std::string(kPlane[c]) + "[" + u + "]";
    switch (g[c]) {
      case TexGen::Off: break;
      case TexGen::ObjectLinear: statements.push_back(target + "dot(gl_ObjectPlane" + plane + ", " + object + ");"); break;
      case TexGen::EyeLinear: statements.push_back(target + "dot(gl_EyePlane" + plane + ", " + eye + ");"); break;
      // GL defines the sphere map for s and t alone (GL_INVALID_ENUM for r and q).
      case TexGen::SphereMap:
        if (c < 2) statements.push_back(target + name + "_r." + kAxis[c] + " / " + name + "_m + 0.5;");
        break;
      case TexGen::ReflectionMap:
        if (c < 3) statements.push_back(target + name + "_r." + kAxis[c] + ";");
        break;
      case TexGen::NormalMap:
        if (c < 3) statements.push_back(target + normal + "." + kAxis[c] + ";");
        break;
    }
  }
  return name;
}

}  // namespace ffl

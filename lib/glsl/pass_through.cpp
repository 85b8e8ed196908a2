// GLSL stage: the program that draws colours the CPU has lit, for ffl's GLSL drawer (render.cpp)
// and the live libGL's CPU path (lib/live/drawer.cpp).
#include <string>

#include "ffl/glsl.h"
#include "texture_env.h"
#include "texture_generation.h"

namespace ffl {

const char* const kLitPassThroughAttributes[7] = {"ffl_position",           "ffl_lit_front",          "ffl_lit_back",
                                                  "ffl_lit_front_secondary", "ffl_lit_back_secondary", "ffl_texcoord0",
                                                  "ffl_eye_normal"};

namespace {

// Unit 0's environment on the lit primary colour p, with the texel `sample` gives.
std::string texturing(const LitPassThroughOptions& o, const std::string& sample) {
  if (!o.texture0) return "";
  std::string out = "  vec4 t = " + sample + ";\n";
  for (const std::string& line : texture_env_statements(o.texture0_env, o.texture0_base, "p", "t")) out += "  " + line + "\n";
  return out;
}

}  // namespace

GlslProgram lit_pass_through(const LitPassThroughOptions& o) {
  if (o.dialect == GlslDialect::Glsl120) {
    std::string v =
        "#version 120\nattribute vec4 ffl_position; attribute vec4 ffl_lit_front, ffl_lit_back;\n"
        "attribute vec3 ffl_lit_front_secondary, ffl_lit_back_secondary; attribute vec4 ffl_texcoord0;\n"
        "attribute vec3 ffl_eye_normal;  // read by texture generation alone\n"
        "uniform mat4 ffl_modelview; uniform mat4 ffl_modelview_projection; uniform mat4 ffl_texture_matrix0;\nvoid main() {\n"
        "  gl_Position = ffl_modelview_projection * ffl_position;\n"
        "  gl_FrontColor = ffl_lit_front; gl_BackColor = ffl_lit_back;\n"
        "  gl_FrontSecondaryColor = vec4(ffl_lit_front_secondary, 0.0); gl_BackSecondaryColor = vec4(ffl_lit_back_secondary, 0.0);\n";
    if (o.fixed_fragment) {
      v += "  vec4 eye = ffl_modelview * ffl_position;\n";
      for (int unit = 0; unit < 4; ++unit) {
        const std::string u = std::to_string(unit);
        std::vector<std::string> statements;
        const std::string coordinate = generated_coordinate(unit, o.texture_generation[unit],
                                                            unit == 0 ? "ffl_texcoord0" : "gl_MultiTexCoord" + u, "ffl_position",
                                                            "eye", "ffl_eye_normal", statements);
        for (const std::string& line : statements) v += "  " + line + "\n";
        v += "  gl_TexCoord[" + u + "] = gl_TextureMatrix[" + u + "] * " + coordinate + ";\n";
      }
      v += "  gl_FogFragCoord = abs(eye.z);\n  gl_ClipVertex = eye;\n}\n";
      return {v, "", {}};
    }
    if (o.texture0) v += "  gl_TexCoord[0] = ffl_texture_matrix0 * ffl_texcoord0;\n";
    v += "}\n";
    const std::string f = std::string("#version 120\n") + (o.texture0 ? "uniform sampler2D ffl_texture0;\n" : "") +
                          "void main() {\n  vec4 p = gl_Color;\n" + texturing(o, "texture2DProj(ffl_texture0, gl_TexCoord[0])") +
                          "  gl_FragColor = clamp(vec4(p.rgb + gl_SecondaryColor.rgb, p.a), 0.0, 1.0);\n}\n";
    return {v, f, {}};
  }
  const std::string version = o.dialect == GlslDialect::Es300 ? "#version 300 es\nprecision highp float;\n" : "#version 330 core\n";
  const std::string q = o.flat ? "flat " : "";
  std::string v = version +
                  "layout(location = 0) in vec4 ffl_position;\nlayout(location = 1) in vec4 ffl_lit_front;\n"
                  "layout(location = 2) in vec4 ffl_lit_back;\nlayout(location = 3) in vec3 ffl_lit_front_secondary;\n"
                  "layout(location = 4) in vec3 ffl_lit_back_secondary;\nuniform mat4 ffl_modelview_projection;\n" +
                  q + "out vec4 f; " + q + "out vec4 b; " + q + "out vec3 fs; " + q + "out vec3 bs;\n";
  std::string f = version + q + "in vec4 f; " + q + "in vec4 b; " + q + "in vec3 fs; " + q + "in vec3 bs;\n";
  if (o.texture0) {
    v += "layout(location = 5) in vec4 ffl_texcoord0;\nuniform mat4 ffl_texture_matrix0;\nout vec4 tc;\n";
    f += "in vec4 tc;\nuniform sampler2D ffl_texture0;\n";
  }
  v += "void main() {\n  gl_Position = ffl_modelview_projection * ffl_position;\n"
       "  f = ffl_lit_front; b = ffl_lit_back; fs = ffl_lit_front_secondary; bs = ffl_lit_back_secondary;\n";
  if (o.texture0) v += "  tc = ffl_texture_matrix0 * ffl_texcoord0;\n";
  v += "}\n";
  f += "layout(location = 0) out vec4 color;\nvoid main() {\n  vec4 p = gl_FrontFacing ? f : b;\n";
  f += texturing(o, "textureProj(ffl_texture0, tc)");
  f += "  color = clamp(vec4(p.rgb + (gl_FrontFacing ? fs : bs), p.a), 0.0, 1.0);\n}\n";
  return {v, f, {}};
}

}  // namespace ffl

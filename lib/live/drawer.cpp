// The live libGL's drawing: one captured primitive at a time into the program's own context,
// with the generated program of its key (compiled once per key), its vertices streamed through
// ffl's own vertex array and buffers, and every binding and enable it changes put back after.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "ffl/cpu.h"
#include "ffl/key.h"
#include "glsl/texture_generation.h"
#include "live/driver.h"
#include "live/live.h"

namespace ffl::live {
namespace {

constexpr int kVertexFloats = 11;  // position, normal, colour; then texture coordinates, where read
constexpr int kLitFloats = 22;     // position, front, back, front and back secondary, texcoord 0 (CPU path)

// Unit 0's GL_TEXTURE_ENV_MODE as ffl's fragment shaders take it (GL_MODULATE for the others).
bool known_env_mode(GLenum mode) { return mode == GL_MODULATE || mode == GL_REPLACE || mode == GL_DECAL || mode == GL_ADD; }
TextureEnv texture_env_of(GLenum mode) {
  switch (mode) {
    case GL_REPLACE: return TextureEnv::Replace;
    case GL_DECAL: return TextureEnv::Decal;
    case GL_ADD: return TextureEnv::Add;
    default: return TextureEnv::Modulate;
  }
}

// What the drawer changes in the program's context, read before and put back after.
struct SavedBindings {
  GLint program = 0, vertex_array = 0, array_buffer = 0;
  bool two_side = false, color_sum = false;
};

}  // namespace

struct LiveDrawer::Impl {
  Profile profile;
  LiveMode mode;
  GlslCache cache;
  struct Program {
    GLuint id = 0;
    bool failed = false;
    bool uploaded = false;
    GlslUniforms last;  // what the program holds: uploads only when this changes
    UploadedUniforms held;  // and then only the uniforms that changed
  };
  std::map<const GlslProgram*, Program> programs;  // cache entries never move
  // The CPU path's programs, by GL_FLAT, textured (with unit 0's environment and format) and
  // the units' coordinate generation.
  std::map<std::tuple<bool, bool, TextureEnv, TextureBase, std::array<UnitTexGen, 4>>, std::pair<GlslProgram, Program>> pass_through;
  GLuint vao = 0;
  mutable bool warned_env_mode = false;
  // ffl's buffers keep their storage: a primitive that fits is copied in, not reallocated.
  struct StreamBuffer {
    GLuint id = 0;
    GLsizeiptr capacity = 0;
  } vbo, ibo, material_vbo;
  std::vector<float> data, materials;
  // Display-list primitives (ListPrimitive) drawn from buffers of their own, filled once: by the
  // list definition and the primitive's number in it.
  struct Kept {
    GLuint vertex_array = 0, vertices = 0, indices = 0;  // the array holds the buffers and the layout
    GLsizei vertex_count = 0, index_count = 0;  // no indices: glDrawArrays
    GLenum mode = 0;
    bool texture0 = false;  // the layout: texture coordinates after the colour
    // What the first vertex took from before glBegin, where ListPrimitive says it inherits.
    glm::vec3 normal{0.0f};
    glm::vec4 color{0.0f}, texcoord{0.0f};
    // The buffers' contents, for merging a run (MergedRun); the generation counts keepings.
    std::vector<float> data;
    std::vector<std::uint32_t> indices_data;
    std::uint64_t generation = 0;
  };
  std::map<std::pair<std::uint64_t, std::uint32_t>, Kept> kept;
  // A run of kept primitives (DisplayListApi's runs of primitives with only attribute calls
  // between) drawn as one list of triangles, by the list and its first member; built from the
  // members' generations, and built again when one of them is kept anew.
  struct MergedRun {
    GLuint vertex_array = 0, vertices = 0, indices = 0;
    GLsizei index_count = 0;
    std::vector<std::uint64_t> generations;  // what the buffers hold
    std::vector<std::uint64_t> merging;      // what merge put in `data`, until upload_merged
  };
  std::map<std::pair<std::uint64_t, std::uint32_t>, MergedRun> merged;
  std::vector<const Kept*> run_parts;
  std::uint64_t next_generation = 1;
  // A glDrawElements primitive's vertices, each recurring element once (share_elements).
  std::vector<std::uint32_t> streamed, indices, element_slot;

  template <class T>
  static void fill(GLenum target, StreamBuffer& b, const std::vector<T>& values) {
    const Driver& d = driver();
    const auto bytes = static_cast<GLsizeiptr>(values.size() * sizeof(T));
    d.BindBuffer(target, b.id);
    if (bytes > b.capacity) {
      b.capacity = std::max<GLsizeiptr>(bytes, 2 * b.capacity);
      d.BufferData(target, b.capacity, nullptr, GL_STREAM_DRAW);
    }
    d.BufferSubData(target, 0, bytes, values.data());
  }

  GLuint build(const GlslProgram& source, Program& p, const char* const attributes[], int count) {
    if (p.id || p.failed) return p.id;
    const Driver& d = driver();
    std::string log;
    auto stage = [&](GLenum type, const std::string& text) {
      const GLuint s = d.CreateShader(type);
      const char* src = text.c_str();
      d.ShaderSource(s, 1, &src, nullptr);
      d.CompileShader(s);
      GLint ok = 0;
      d.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
      if (!ok) {
        char text_log[2048] = "";
        d.GetShaderInfoLog(s, sizeof text_log, nullptr, text_log);
        log += text_log;
      }
      return s;
    };
    const GLuint program = d.CreateProgram();
    const GLuint vs = stage(GL_VERTEX_SHADER, source.vertex);
    d.AttachShader(program, vs);
    GLuint fs = 0;
    if (!source.fragment.empty()) {
      fs = stage(GL_FRAGMENT_SHADER, source.fragment);
      d.AttachShader(program, fs);
    }
    if (attributes) {
      for (int a = 0; a < count; ++a) d.BindAttribLocation(program, a, attributes[a]);
    } else {
      for (const GlslAttributeName& a : glsl_attribute_names()) d.BindAttribLocation(program, a.location, a.name);
    }
    d.LinkProgram(program);
    GLint linked = 0;
    d.GetProgramiv(program, GL_LINK_STATUS, &linked);
    if (!linked) {
      char text_log[2048] = "";
      d.GetProgramInfoLog(program, sizeof text_log, nullptr, text_log);
      log += text_log;
    }
    d.DeleteShader(vs);
    if (fs) d.DeleteShader(fs);
    if (!linked) {
      std::fprintf(stderr, "libffl_gl: a generated program did not build; its primitives are not drawn:\n%s\n", log.c_str());
      p.failed = true;
      return 0;
    }
    ++stats().programs;
    if (stats().frames > 0) ++stats().programs_after_first_frame;
    return p.id = program;
  }

  // The key of the state's program. GLSL 1.20 has no `flat`: there GL_FLAT is the driver's
  // (glShadeModel reaches it too) and the program is the same, so flat and smooth share one.
  // Unlit, the key keeps GL_NORMALIZE and GL_RESCALE_NORMAL, which texture generation's
  // normal-reading modes take the eye normal under, as lighting would.
  ShadingKey program_key(const LightingState& state) const {
    ShadingKey key = make_key(state);
    if (profile == Profile::Compatibility) key.flat = false;
    if (!key.lighting) {
      key.normalize = state.normalize;
      key.rescale_normal = state.rescale_normal && !state.normalize;
    }
    return key;
  }

  GlslOptions options_for(const LightingState& state, const ShadingKey& key, bool vertex_materials, const TextureUnit0& texture,
                          const DriverFixedFunction& fixed) const {
    GlslOptions go;
    go.dialect = profile == Profile::Compatibility ? GlslDialect::Glsl120 : profile == Profile::Core ? GlslDialect::Glsl330 : GlslDialect::Es300;
    go.mode = mode == LiveMode::PerFragment ? LightingMode::PerFragment : LightingMode::PerVertex;
    go.max_lights = static_cast<int>(state.lights.size());
    go.vertex_materials = vertex_materials;
    go.fixed_fragment = profile == Profile::Compatibility && go.mode == LightingMode::PerVertex;
    // The fixed fragment stage textures by itself: unit 0's coordinates go with every vertex
    // while it textures. Elsewhere ffl's fragment shader textures unit 0's 2D texture, in
    // GL_MODULATE. The back and secondary colours are written where the drawer turns on
    // GL_VERTEX_PROGRAM_TWO_SIDE and GL_COLOR_SUM (stream_and_draw).
    if (go.fixed_fragment) {
      go.fixed_fragment_reads = fixed.reads;
      go.fixed_fragment_reads.back_colors = key.lighting && key.two_side;
      go.fixed_fragment_reads.secondary_colors = key.lighting && key.separate_specular;
    } else if (profile == Profile::Compatibility) {
      // ffl's fragment shader textures unit 0, and fogs and alpha-tests as the fixed stage would.
      go.fixed_fragment_reads.texture_generation[0] = fixed.reads.texture_generation[0];
      go.fixed_fragment_stage = fixed.stage;
    }
    go.texture0 = go.fixed_fragment ? (fixed.reads.texture_units & 1) != 0 : texture.enabled;
    if (go.texture0 && !go.fixed_fragment) {
      go.texture0_base = texture.base;
      go.texture0_env = texture_env_of(texture.env_mode);
    }
    if (go.texture0 && !go.fixed_fragment && !known_env_mode(texture.env_mode) && !warned_env_mode) {
      std::fprintf(stderr,
                   "libffl_gl: GL_TEXTURE_ENV_MODE 0x%04x is drawn as GL_MODULATE; ffl's shaders have GL_MODULATE, GL_REPLACE, "
                   "GL_DECAL and GL_ADD\n",
                   texture.env_mode);
      warned_env_mode = true;
    }
    return go;
  }

  void ensure_buffers() {
    if (vao) return;
    const Driver& d = driver();
    d.GenVertexArrays(1, &vao);
    for (StreamBuffer* b : {&vbo, &ibo, &material_vbo}) d.GenBuffers(1, &b->id);
  }

  // `array_buffer`: whether the draw binds GL_ARRAY_BUFFER, which is not a vertex array's state
  // (a kept primitive's draw only binds its vertex array).
  SavedBindings save(bool compat, bool array_buffer) const {
    const Driver& d = driver();
    SavedBindings s;
    d.GetIntegerv(GL_CURRENT_PROGRAM, &s.program);
    d.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vertex_array);
    if (array_buffer) d.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &s.array_buffer);
    if (compat) {
      s.two_side = d.IsEnabled(GL_VERTEX_PROGRAM_TWO_SIDE);
      s.color_sum = d.IsEnabled(GL_COLOR_SUM);
    }
    return s;
  }
  // Puts back what save read; the enables only where the draw changed them.
  void restore(const SavedBindings& s, bool compat, bool array_buffer, bool two_side, bool color_sum) const {
    const Driver& d = driver();
    d.UseProgram(static_cast<GLuint>(s.program));
    d.BindVertexArray(static_cast<GLuint>(s.vertex_array));
    if (array_buffer) d.BindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(s.array_buffer));
    if (compat) {
      if (two_side != s.two_side) s.two_side ? d.Enable(GL_VERTEX_PROGRAM_TWO_SIDE) : d.Disable(GL_VERTEX_PROGRAM_TWO_SIDE);
      if (color_sum != s.color_sum) s.color_sum ? d.Enable(GL_COLOR_SUM) : d.Disable(GL_COLOR_SUM);
    }
  }

  void upload(Program& p, const GlslProgram& generated, const GlslUniforms& u) {
    if (p.uploaded && p.last == u) return;
    const Driver& d = driver();
    GlUniformFunctions table;
    table.GetUniformLocation = d.GetUniformLocation;
    table.Uniform1iv = d.Uniform1iv;
    table.Uniform1fv = d.Uniform1fv;
    table.Uniform3fv = d.Uniform3fv;
    table.Uniform4fv = d.Uniform4fv;
    table.UniformMatrix3fv = d.UniformMatrix3fv;
    table.UniformMatrix4fv = d.UniformMatrix4fv;
    upload_uniforms(table, p.id, generated, u, &p.held);
    p.last = u;
    p.uploaded = true;
    ++stats().uniform_uploads;
  }

  // glDrawElements's primitives name each vertex by its element, and a recurring element is the
  // same vertex: `streamed` gets each once (the capture's vertex numbers) and `indices` the
  // primitive's order over them, so that the driver shades each once, as it would the program's
  // own indexed draw. False for other primitives, or where nothing recurs.
  bool share_elements(const Capture& capture, const CapturedPrimitive& prim) {
    constexpr std::uint32_t kNone = UINT32_MAX;
    std::uint32_t highest = 0;
    for (std::uint32_t i = prim.first; i < prim.first + prim.count; ++i) {
      const std::uint32_t e = capture.vertices[i].element;
      if (e == Context::kNoElement) return false;
      highest = std::max(highest, e);
    }
    if (highest >= 8 * prim.count) return false;  // sparse elements: the table would cost more than it saves
    element_slot.assign(highest + 1, kNone);
    streamed.clear();
    indices.clear();
    for (std::uint32_t i = prim.first; i < prim.first + prim.count; ++i) {
      std::uint32_t& slot = element_slot[capture.vertices[i].element];
      if (slot == kNone) {
        slot = static_cast<std::uint32_t>(streamed.size());
        streamed.push_back(i);
      }
      indices.push_back(slot);
    }
    return streamed.size() < prim.count;
  }

  // The primitive as the driver takes it: a core or ES context has no quads or polygons. With
  // `shared` (share_elements), by index over the vertices streamed.
  void issue(const CapturedPrimitive& prim, const Capture& capture, bool flat, bool shared) {
    const Driver& d = driver();
    std::vector<std::uint32_t> tris =
        profile == Profile::Compatibility ? std::vector<std::uint32_t>{}
                                          : triangles_for(prim.mode, 0, prim.count, flat, needs_clipping(capture, prim));
    const GLenum mode = tris.empty() ? prim.mode : GL_TRIANGLES;
    if (shared && !tris.empty())
      for (std::uint32_t& t : tris) t = indices[t];
    const std::vector<std::uint32_t>& order = shared && tris.empty() ? indices : tris;
    if (order.empty()) return d.DrawArrays(prim.mode, 0, static_cast<GLsizei>(prim.count));
    fill(GL_ELEMENT_ARRAY_BUFFER, ibo, order);
    d.DrawElements(mode, static_cast<GLsizei>(order.size()), GL_UNSIGNED_INT, nullptr);
  }

  // One attribute of the interleaved vertices in `data`: location, floats, offset in floats.
  struct Attribute {
    GLuint location;
    int size, offset;
  };

  // Points the bound vertex array's attributes into the bound array buffer (interleaved, as
  // `layout` says), and with vertex materials into ffl's material buffer, filled from `materials`.
  void point_attributes(int floats_per_vertex, std::initializer_list<Attribute> layout, bool vertex_materials) {
    const Driver& d = driver();
    const GLsizei stride = floats_per_vertex * static_cast<GLsizei>(sizeof(float));
    std::uint32_t enabled = 0;
    for (const Attribute& a : layout) {
      d.VertexAttribPointer(a.location, a.size, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<void*>(static_cast<std::uintptr_t>(a.offset * sizeof(float))));
      enabled |= 1u << a.location;
    }
    if (vertex_materials) {
      fill(GL_ARRAY_BUFFER, material_vbo, materials);
      set_material_attributes(d.VertexAttribPointer);
      for (int a = GlslAttributes::kMaterial; a <= GlslAttributes::kMaterialShininess; ++a) enabled |= 1u << a;
    }
    for (GLuint a = 0; a <= GlslAttributes::kTexCoord0; ++a)
      enabled & (1u << a) ? d.EnableVertexAttribArray(a) : d.DisableVertexAttribArray(a);
  }

  // Every path once the program is built: save what the drawer changes, bind `vertex_array`
  // and let `vertices` fill and point it (a kept primitive's array is pointed once, when kept;
  // `array_buffer`: vertices binds GL_ARRAY_BUFFER), use the program and set its uniforms, `draw`,
  // and put the program's own bindings back.
  template <class Vertices, class SetUniforms, class Draw>
  void draw_with(GLuint program, GLuint vertex_array, bool array_buffer, bool two_side, bool color_sum, Vertices vertices,
                 SetUniforms set_uniforms, Draw draw) {
    const Driver& d = driver();
    const bool compat = profile == Profile::Compatibility;
    const SavedBindings saved = save(compat, array_buffer);
    d.BindVertexArray(vertex_array);
    vertices();
    d.UseProgram(program);
    set_uniforms();
    if (compat) {
      // With a vertex shader GL applies two-sided colour and the colour sum only when asked.
      if (two_side != saved.two_side) two_side ? d.Enable(GL_VERTEX_PROGRAM_TWO_SIDE) : d.Disable(GL_VERTEX_PROGRAM_TWO_SIDE);
      if (color_sum != saved.color_sum) color_sum ? d.Enable(GL_COLOR_SUM) : d.Disable(GL_COLOR_SUM);
    }
    draw();
    restore(saved, compat, array_buffer, two_side, color_sum);
  }

  // The vertices streamed through ffl's buffers, from `data`, and the primitive issued.
  template <class SetUniforms>
  // `other_units`: the units 1 to 3 whose coordinates follow the layout's in `data`
  // (append_other_texcoords).
  void stream_and_draw(const Capture& capture, const CapturedPrimitive& prim, GLuint program, int floats_per_vertex,
                       std::initializer_list<Attribute> layout, bool vertex_materials, bool two_side, bool color_sum,
                       bool flat, bool shared, SetUniforms set_uniforms, std::uint8_t other_units = 0) {
    ensure_buffers();
    draw_with(
        program, vao, true, two_side, color_sum,
        [&] {
          fill(GL_ARRAY_BUFFER, vbo, data);
          point_attributes(floats_per_vertex, layout, vertex_materials);
          point_other_texcoords(other_units, floats_per_vertex, floats_per_vertex - 4 * std::popcount(other_units));
          driver().BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo.id);
        },
        set_uniforms, [&] { issue(prim, capture, flat, shared); });
  }

  // The units 1 to 3 (bit u) whose coordinates a draw carries with each vertex: those a
  // compatibility context's fixed fragment stage textures with, where the program gave any.
  std::uint8_t other_units(const DriverFixedFunction& fixed, const OtherTexcoords* other) const {
    if (!other || profile != Profile::Compatibility || mode == LiveMode::PerFragment || !driver().ClientActiveTexture) return 0;
    return fixed.reads.texture_units & 0xE;
  }
  void append_other_texcoords(const OtherTexcoords& other, std::uint32_t vertex, std::uint8_t units) {
    for (int u = 1; u <= 3; ++u)
      if (units & (1u << u)) {
        const glm::vec4& c = other[vertex][u - 1];
        data.insert(data.end(), {c.s, c.t, c.p, c.q});
      }
  }
  // GLSL 1.20's gl_MultiTexCoordU reads unit u's texture-coordinate array: in ffl's vertex array,
  // pointed at the coordinates from `offset` floats on where the draw carries them, off for the
  // others (and left alone while none was ever on).
  bool other_arrays_on = false;
  void point_other_texcoords(std::uint8_t units, int floats_per_vertex, int offset) {
    if (!units && !other_arrays_on) return;
    const Driver& d = driver();
    GLint saved = GL_TEXTURE0;
    d.GetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &saved);
    for (GLenum u = 1; u <= 3; ++u) {
      d.ClientActiveTexture(GL_TEXTURE0 + u);
      if (units & (1u << u)) {
        d.TexCoordPointer(4, GL_FLOAT, floats_per_vertex * static_cast<GLsizei>(sizeof(float)),
                          reinterpret_cast<void*>(static_cast<std::uintptr_t>(offset * sizeof(float))));
        d.EnableClientState(GL_TEXTURE_COORD_ARRAY);
        offset += 4;
      } else {
        d.DisableClientState(GL_TEXTURE_COORD_ARRAY);
      }
    }
    d.ClientActiveTexture(static_cast<GLenum>(saved));
    other_arrays_on = units != 0;
  }

  static void draw_kept_buffers(const Kept& k) {
    const Driver& d = driver();
    if (k.index_count > 0) d.DrawElements(k.mode, k.index_count, GL_UNSIGNED_INT, nullptr);
    else d.DrawArrays(k.mode, 0, k.vertex_count);
  }

  // The program for the key, built once; null if it does not build.
  Program* program_for(const ShadingKey& key, const GlslOptions& go, const GlslProgram*& generated) {
    generated = &cache.get(key, go);
    Program& program = programs[generated];
    if (!program.id && !program.failed) stats().key(key);  // each key drawn builds a program first
    return build(*generated, program, nullptr, 0) ? &program : nullptr;
  }

  static constexpr std::initializer_list<Attribute> kPlainLayout = {
      {GlslAttributes::kPosition, 4, 0}, {GlslAttributes::kNormal, 3, 4}, {GlslAttributes::kColor, 4, 7}};
  static constexpr std::initializer_list<Attribute> kTexturedLayout = {
      {GlslAttributes::kPosition, 4, 0}, {GlslAttributes::kNormal, 3, 4}, {GlslAttributes::kColor, 4, 7},
      {GlslAttributes::kTexCoord0, 4, 11}};

  // The generated program's uniforms for the state, and ffl's texture matrix where its own
  // fragment shader textures.
  void set_state_uniforms(Program& program, const GlslProgram& generated, const LightingState& state, const ShadingKey& key,
                    const glm::mat4& modelview, const glm::mat4& projection, const GlslOptions& go, const TextureUnit0& texture) {
    GlslUniforms u = make_uniforms(state, key, modelview, projection, go);
    if (go.texture0 && !go.fixed_fragment) u.texture_matrix0 = texture.matrix;
    upload(program, generated, u);
  }

  // What a kept draw's program and uniforms follow from. A kept primitive drawn under the same
  // inputs as the kept draw before it (the primitives of one list, with only attributes between)
  // uses that draw's program, whose uniforms are already set, without deriving them again.
  struct KeptInputs {
    const Context* context = nullptr;
    std::uint64_t state_version = 0;
    glm::mat4 modelview{0.0f}, projection{0.0f};
    TextureUnit0 texture{false, 0, glm::mat4(0.0f)};
    DriverFixedFunction fixed;
    friend bool operator==(const KeptInputs&, const KeptInputs&) = default;
  };
  struct LastKeptDraw {
    KeptInputs inputs;
    Program* program = nullptr;  // none: the next kept draw derives its own
    bool texture0 = false, two_side = false, color_sum = false;
  } last_kept;

  // The program and uniforms for a kept draw under ctx's state: those of the kept draw before
  // it when the inputs are the same (last_kept), else derived (`fresh`: draw_prepared then sets
  // the uniforms, with the program in use). False where the program failed.
  struct KeptDraw {
    bool fresh = false;
    ShadingKey key;
    GlslOptions go;
    const GlslProgram* generated = nullptr;
  };
  bool prepare_kept(const Context& ctx, const TextureUnit0& texture, const DriverFixedFunction& fixed, KeptDraw& out) {
    const KeptInputs inputs{&ctx, ctx.state_version(), ctx.modelview(), ctx.projection(), texture, fixed};
    out.fresh = !(last_kept.program && last_kept.inputs == inputs);
    if (!out.fresh) return true;
    last_kept.program = nullptr;
    out.key = program_key(ctx.state());
    out.go = options_for(ctx.state(), out.key, false, texture, fixed);
    Program* program = program_for(out.key, out.go, out.generated);
    if (!program) return false;
    last_kept = {inputs, program, out.go.texture0, out.key.lighting && out.key.two_side, out.go.fixed_fragment_reads.secondary_colors};
    return true;
  }
  // `array_buffer`: `vertices` binds GL_ARRAY_BUFFER (draw_with).
  template <class Vertices, class Draw>
  void draw_prepared(const KeptDraw& prepared, const Context& ctx, const TextureUnit0& texture, GLuint vertex_array,
                     bool array_buffer, Vertices vertices, Draw draw) {
    draw_with(
        last_kept.program->id, vertex_array, array_buffer, last_kept.two_side, last_kept.color_sum, vertices,
        [&] {
          if (prepared.fresh)
            set_state_uniforms(*last_kept.program, *prepared.generated, ctx.state(), prepared.key, ctx.modelview(), ctx.projection(),
                               prepared.go, texture);
        },
        draw);
  }

  // The kept primitive, if its first vertex would take the same attributes from ctx now as
  // when it was kept (the flags: which it takes from before).
  const Kept* find_kept(const ListPrimitive& p, const Context& ctx) const {
    const auto it = kept.find({p.list, p.index});
    if (it == kept.end()) return nullptr;
    const Kept& k = it->second;
    if ((p.inherits_normal && k.normal != ctx.current_normal()) || (p.inherits_color && k.color != ctx.current_color()) ||
        (p.inherits_texcoord && k.texcoord != ctx.current_texcoord()))
      return nullptr;
    return &k;
  }

  // A list primitive kept before (LiveDrawer::draw_kept).
  bool draw_kept(const ListPrimitive& p, const Context& ctx, const TextureUnit0& texture, const DriverFixedFunction& fixed) {
    const Kept* k = find_kept(p, ctx);
    if (!k) return false;
    KeptDraw prepared;
    if (!prepare_kept(ctx, texture, fixed, prepared)) return true;  // not drawn, as a primitive whose program failed
    if (last_kept.texture0 != k->texture0) {
      last_kept.program = nullptr;  // its uniforms were not set
      return false;
    }
    ++stats().draws;
    stats().vertices += p.vertices;
    draw_prepared(prepared, ctx, texture, k->vertex_array, false, [] {}, [&] { draw_kept_buffers(*k); });
    return true;
  }

  // A run of kept primitives as one draw of triangles (LiveDrawer::draw_kept_run). Only where
  // that draws what the primitives would: filled polygons, and quads and polygons flat, whose
  // diagonals then do not show (smooth, Mesa splits them by whether the draw is clipped);
  // flat under the last-vertex convention, which triangles_for keeps.
  bool draw_kept_run(std::span<const ListPrimitive> members, const Context& ctx, const TextureUnit0& texture,
                     const DriverFixedFunction& fixed, bool first_vertex_convention) {
    const RasterState& raster = ctx.raster();
    if (raster.polygon_mode[0] != gl::FILL || raster.polygon_mode[1] != gl::FILL) return false;
    const bool flat = ctx.state().shade_model == gl::FLAT;
    if (flat && first_vertex_convention) return false;
    run_parts.clear();
    for (const ListPrimitive& m : members) {
      const bool polygonal = m.mode == gl::TRIANGLES || m.mode == gl::TRIANGLE_STRIP || m.mode == gl::TRIANGLE_FAN;
      const bool split = m.mode == gl::QUADS || m.mode == gl::QUAD_STRIP || m.mode == gl::POLYGON;
      if (!(polygonal || (split && flat))) return false;
      const Kept* k = find_kept(m, ctx);
      if (!k || (!run_parts.empty() && k->texture0 != run_parts.front()->texture0)) return false;
      run_parts.push_back(k);
    }
    MergedRun& run = merged[{members.front().list, members.front().index}];
    const bool rebuilt = !merged_is_current(run);
    if (rebuilt) merge(run);
    if (run.index_count == 0) return false;
    KeptDraw prepared;
    if (!prepare_kept(ctx, texture, fixed, prepared)) return true;  // not drawn, as primitives whose program failed
    if (last_kept.texture0 != run_parts.front()->texture0) {
      last_kept.program = nullptr;  // its uniforms were not set
      return false;
    }
    ++stats().draws;
    for (const ListPrimitive& m : members) stats().vertices += m.vertices;
    draw_prepared(
        prepared, ctx, texture, run.vertex_array, rebuilt,
        [&] {
          if (rebuilt) upload_merged(run);
        },
        [&] { driver().DrawElements(GL_TRIANGLES, run.index_count, GL_UNSIGNED_INT, nullptr); });
    return true;
  }

  bool merged_is_current(const MergedRun& run) const {
    if (run.generations.size() != run_parts.size()) return false;
    for (std::size_t i = 0; i < run_parts.size(); ++i)
      if (run.generations[i] != run_parts[i]->generation) return false;
    return true;
  }

  // The run's vertices and triangles from run_parts, into `data` and `indices` (upload_merged
  // fills its buffers from them).
  void merge(MergedRun& run) {
    if (!run.vertex_array) driver().GenVertexArrays(1, &run.vertex_array);
    run.merging.clear();
    data.clear();
    indices.clear();
    const int floats = kVertexFloats + (run_parts.front()->texture0 ? 4 : 0);
    for (const Kept* k : run_parts) {
      run.merging.push_back(k->generation);
      const auto base = static_cast<std::uint32_t>(data.size() / static_cast<std::size_t>(floats));
      // The primitive's vertices in its order, over its own buffer: its indices, or each once.
      const auto count = static_cast<std::uint32_t>(k->indices_data.empty() ? k->vertex_count : k->indices_data.size());
      auto vertex = [&](std::uint32_t n) { return base + (k->indices_data.empty() ? n : k->indices_data[n]); };
      if (k->mode == gl::TRIANGLES) {
        for (std::uint32_t n = 0; n + 3 <= count; n += 3) indices.insert(indices.end(), {vertex(n), vertex(n + 1), vertex(n + 2)});
      } else if (k->mode == gl::TRIANGLE_STRIP) {
        // Triangle n is (n, n+1, n+2), its first two swapped for odd n to keep the winding; each
        // ends with its provoking vertex.
        for (std::uint32_t n = 0; n + 3 <= count; ++n)
          indices.insert(indices.end(), {vertex(n % 2 ? n + 1 : n), vertex(n % 2 ? n : n + 1), vertex(n + 2)});
      } else if (k->mode == gl::TRIANGLE_FAN) {
        for (std::uint32_t n = 1; n + 2 <= count; ++n) indices.insert(indices.end(), {vertex(0), vertex(n), vertex(n + 1)});
      } else {
        for (std::uint32_t t : triangles_for(k->mode, 0, count, true, false)) indices.push_back(vertex(t));
      }
      data.insert(data.end(), k->data.begin(), k->data.end());
    }
    share_identical_vertices(floats);
    run.index_count = static_cast<GLsizei>(indices.size());
  }

  // Vertices with the same bits in `data` become one, which `indices` then name: the members
  // of a run share positions where they meet (a gear's faces and teeth), and the driver shades
  // each vertex once, as Mesa's own display lists do.
  void share_identical_vertices(int floats) {
    const std::size_t size = static_cast<std::size_t>(floats) * sizeof(float);
    const auto count = static_cast<std::uint32_t>(data.size() / static_cast<std::size_t>(floats));
    std::unordered_map<std::string_view, std::uint32_t> first_of;
    first_of.reserve(count);
    std::vector<std::uint32_t> renumbered(count);
    std::vector<float> unique;
    unique.reserve(data.size());
    for (std::uint32_t v = 0; v < count; ++v) {
      const std::string_view bits(reinterpret_cast<const char*>(data.data() + std::size_t(v) * floats), size);
      const auto [it, fresh] = first_of.try_emplace(bits, static_cast<std::uint32_t>(unique.size() / floats));
      if (fresh) unique.insert(unique.end(), data.begin() + std::ptrdiff_t(v) * floats, data.begin() + std::ptrdiff_t(v + 1) * floats);
      renumbered[v] = it->second;
    }
    for (std::uint32_t& i : indices) i = renumbered[i];
    data = std::move(unique);
  }

  // With the run's vertex array bound: its buffers filled from merge's `data` and `indices`.
  void upload_merged(MergedRun& run) {
    const Driver& d = driver();
    if (!run.vertices) {
      GLuint ids[2];
      d.GenBuffers(2, ids);
      run.vertices = ids[0];
      run.indices = ids[1];
    }
    d.BindBuffer(GL_ARRAY_BUFFER, run.vertices);
    d.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    const bool textured = run_parts.front()->texture0;
    point_attributes(kVertexFloats + (textured ? 4 : 0), textured ? kTexturedLayout : kPlainLayout, false);
    d.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, run.indices);
    d.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    run.generations = run.merging;
  }

  void forget(std::uint64_t list) {
    const Driver& d = driver();
    for (auto it = kept.lower_bound({list, 0}); it != kept.end() && it->first.first == list; it = kept.erase(it)) {
      const GLuint buffers[] = {it->second.vertices, it->second.indices};
      d.DeleteBuffers(2, buffers);
      d.DeleteVertexArrays(1, &it->second.vertex_array);
    }
    for (auto it = merged.lower_bound({list, 0}); it != merged.end() && it->first.first == list; it = merged.erase(it)) {
      const GLuint buffers[] = {it->second.vertices, it->second.indices};
      d.DeleteBuffers(2, buffers);
      d.DeleteVertexArrays(1, &it->second.vertex_array);
    }
  }

  void draw_generated(const Capture& capture, const CapturedPrimitive& prim, const TextureUnit0& texture,
                      const DriverFixedFunction& fixed, const ListPrimitive* keep, const OtherTexcoords* other) {
    last_kept.program = nullptr;  // this draw may set the uniforms of that program
    const LightingState& state = capture.states[capture.vertices[prim.first].state];
    bool several = false;
    for (std::uint32_t i = prim.first + 1; i < prim.first + prim.count && !several; ++i) {
      const std::uint32_t s = capture.vertices[i].state;
      several = s != capture.vertices[prim.first].state && !lit_alike(state, capture.states[s]);
    }
    const ShadingKey key = program_key(state);
    const GlslOptions go = options_for(state, key, several, texture, fixed);
    const GlslProgram* generated = nullptr;
    Program* program = program_for(key, go, generated);
    if (!program) return;

    const bool shared = !several && share_elements(capture, prim);
    const std::uint8_t units = other_units(fixed, other);
    data.clear();
    auto append = [&](std::uint32_t i) {
      const CapturedVertex& v = capture.vertices[i];
      data.insert(data.end(), {v.position.x, v.position.y, v.position.z, v.position.w, v.normal.x, v.normal.y, v.normal.z,
                               v.color.r, v.color.g, v.color.b, v.color.a});
      if (go.texture0) data.insert(data.end(), {v.texcoord.s, v.texcoord.t, v.texcoord.p, v.texcoord.q});
      if (units) append_other_texcoords(*other, i, units);
    };
    if (shared) {
      for (std::uint32_t i : streamed) append(i);
    } else {
      for (std::uint32_t i = prim.first; i < prim.first + prim.count; ++i) append(i);
    }
    if (several) {
      materials.clear();
      for (std::uint32_t i = prim.first; i < prim.first + prim.count; ++i)
        append_vertex_materials(capture.states[capture.vertices[i].state], materials);
    }
    const auto uniforms = [&] {
      set_state_uniforms(*program, *generated, state, key, capture.vertices[prim.first].modelview, prim.projection, go, texture);
    };
    const int floats = kVertexFloats + (go.texture0 ? 4 : 0) + 4 * std::popcount(units);
    const std::initializer_list<Attribute> layout = go.texture0 ? kTexturedLayout : kPlainLayout;
    const bool two_side = key.lighting && key.two_side, color_sum = go.fixed_fragment_reads.secondary_colors;
    // A list primitive (a compatibility context's: the driver takes its mode as it is) gets
    // buffers of its own, drawn from again while the list and what it inherits stay the same.
    if (keep && !several && !units && profile == Profile::Compatibility) {
      const Driver& d = driver();
      Kept& k = kept[{keep->list, keep->index}];
      if (!k.vertices) {
        GLuint ids[2];
        d.GenBuffers(2, ids);
        k.vertices = ids[0];
        k.indices = ids[1];
        d.GenVertexArrays(1, &k.vertex_array);
      }
      const CapturedVertex& first = capture.vertices[prim.first];
      k.mode = prim.mode;
      k.texture0 = go.texture0;
      k.normal = first.normal;
      k.color = first.color;
      k.texcoord = first.texcoord;
      k.vertex_count = static_cast<GLsizei>(data.size() / static_cast<std::size_t>(floats));
      k.index_count = shared ? static_cast<GLsizei>(indices.size()) : 0;
      k.data = data;
      if (shared) k.indices_data = indices;
      else k.indices_data.clear();
      k.generation = next_generation++;
      draw_with(
          program->id, k.vertex_array, true, two_side, color_sum,
          [&] {
            d.BindBuffer(GL_ARRAY_BUFFER, k.vertices);
            d.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
            point_attributes(floats, layout, false);
            d.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, k.indices);
            if (shared)
              d.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                           GL_STATIC_DRAW);
          },
          uniforms, [&] { draw_kept_buffers(k); });
      return;
    }
    stream_and_draw(capture, prim, program->id, floats, layout, several, two_side, color_sum, state.shade_model == gl::FLAT, shared,
                    uniforms, units);
  }

  // The CPU path's vertices (kLitPassThroughAttributes), with the eye normal after them where
  // texture generation reads it.
  static constexpr std::initializer_list<Attribute> kLitLayout = {{0, 4, 0},  {1, 4, 4},  {2, 4, 8},
                                                                  {3, 3, 12}, {4, 3, 15}, {5, 4, 18}};
  static constexpr std::initializer_list<Attribute> kLitWithNormalLayout = {{0, 4, 0},  {1, 4, 4},  {2, 4, 8},          {3, 3, 12},
                                                                            {4, 3, 15}, {5, 4, 18}, {6, 3, kLitFloats}};

  void draw_cpu(const Capture& capture, const CapturedPrimitive& prim, const TextureUnit0& texture,
                const DriverFixedFunction& fixed, const OtherTexcoords* other) {
    const Driver& d = driver();
    const LightingState& first_state = capture.states[capture.vertices[prim.first].state];
    const bool flat = first_state.shade_model == gl::FLAT;
    const bool compat = profile == Profile::Compatibility;
    const bool textured = !compat && texture.enabled;
    // A compatibility context keeps its fixed fragment stage, which textures by itself; the
    // program generates the coordinates of the units it fixed, some from the eye normal.
    std::array<UnitTexGen, 4> generation{};
    bool eye_normals = false;
    const std::uint8_t units = other_units(fixed, other);
    for (int unit = 0; compat && unit < 4; ++unit) {
      if (!(fixed.reads.texture_units & (1u << unit))) continue;
      generation[unit] = fixed.reads.texture_generation[unit];
      eye_normals |= generation_reads_normal(generation[unit]);
    }
    const TextureEnv env = textured ? texture_env_of(texture.env_mode) : TextureEnv::Modulate;
    const TextureBase base = textured ? texture.base : TextureBase::Rgba;
    auto& [source, program] = pass_through[{flat && !compat, textured, env, base, generation}];
    if (source.vertex.empty()) {
      LitPassThroughOptions o{compat ? GlslDialect::Glsl120 : profile == Profile::Core ? GlslDialect::Glsl330 : GlslDialect::Es300,
                              flat && !compat, compat, textured, env, base};
      o.texture_generation = generation;
      source = lit_pass_through(o);
    }
    if (!build(source, program, kLitPassThroughAttributes, 7)) return;
    data.clear();
    for (std::uint32_t i = prim.first; i < prim.first + prim.count; ++i) {
      const CapturedVertex& v = capture.vertices[i];
      const LightingState& state = capture.states[v.state];
      const LitColors<float> c = light_vertex(state, VertexInput<float>{v.position, v.normal, v.color, v.modelview});
      data.insert(data.end(), {v.position.x, v.position.y, v.position.z, v.position.w, c.front_primary.r, c.front_primary.g,
                               c.front_primary.b, c.front_primary.a, c.back_primary.r, c.back_primary.g, c.back_primary.b,
                               c.back_primary.a, c.front_secondary.r, c.front_secondary.g, c.front_secondary.b,
                               c.back_secondary.r, c.back_secondary.g, c.back_secondary.b, v.texcoord.s, v.texcoord.t,
                               v.texcoord.p, v.texcoord.q});
      if (eye_normals) {
        const glm::vec3 n = eye_normal(state, v.modelview, v.normal);
        data.insert(data.end(), {n.x, n.y, n.z});
      }
      if (units) append_other_texcoords(*other, i, units);
    }
    const glm::mat4& modelview = capture.vertices[prim.first].modelview;
    stream_and_draw(capture, prim, program.id, kLitFloats + (eye_normals ? 3 : 0) + 4 * std::popcount(units),
                    eye_normals ? kLitWithNormalLayout : kLitLayout, false, first_state.lighting && first_state.model.two_side, true,
                    flat, false, [&] {
                      const glm::mat4 mvp = prim.projection * modelview;
                      d.UniformMatrix4fv(d.GetUniformLocation(program.id, "ffl_modelview_projection"), 1, GL_FALSE, glm::value_ptr(mvp));
                      if (compat)
                        d.UniformMatrix4fv(d.GetUniformLocation(program.id, "ffl_modelview"), 1, GL_FALSE, glm::value_ptr(modelview));
                      else
                        d.UniformMatrix4fv(d.GetUniformLocation(program.id, "ffl_texture_matrix0"), 1, GL_FALSE,
                                           glm::value_ptr(texture.matrix));
                    },
                    units);
  }
};

LiveDrawer::LiveDrawer(Profile profile, LiveMode mode) : impl_(std::make_unique<Impl>()) {
  impl_->profile = profile;
  impl_->mode = mode;
}
// The GL objects are left to the context: it may not be current when this runs.
LiveDrawer::~LiveDrawer() = default;

void LiveDrawer::draw(const Capture& capture, const CapturedPrimitive& prim, const TextureUnit0& texture,
                      const DriverFixedFunction& fixed, const ListPrimitive* keep, const OtherTexcoords* other) {
  if (!driver().UseProgram) return;
  ++stats().draws;
  stats().vertices += prim.count;
  if (impl_->mode == LiveMode::Cpu) impl_->draw_cpu(capture, prim, texture, fixed, other);
  else impl_->draw_generated(capture, prim, texture, fixed, keep, other);
}

bool LiveDrawer::draw_kept_run(std::span<const ListPrimitive> members, const Context& ctx, const TextureUnit0& texture,
                               const DriverFixedFunction& fixed, bool first_vertex_convention) {
  if (!driver().UseProgram || impl_->mode == LiveMode::Cpu || impl_->profile != Profile::Compatibility) return false;
  return impl_->draw_kept_run(members, ctx, texture, fixed, first_vertex_convention);
}

bool LiveDrawer::draw_kept(const ListPrimitive& p, const Context& ctx, const TextureUnit0& texture,
                           const DriverFixedFunction& fixed) {
  if (!driver().UseProgram || impl_->mode == LiveMode::Cpu) return false;
  return impl_->draw_kept(p, ctx, texture, fixed);
}

void LiveDrawer::forget(std::uint64_t list) {
  if (driver().DeleteBuffers) impl_->forget(list);
}

}  // namespace ffl::live

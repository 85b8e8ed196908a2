// The live libGL (libffl_gl.so): ffl's state machine in front of the program's own GL context.
// The calls ffl models reach a C API context per GL context; each primitive is drawn at its
// glEnd (glDrawArrays, glCallList, ...) into the program's context with ffl's generated program
// for its key; everything else goes to the system's libGL.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ffl/capture.h"
#include "ffl/display_lists.h"
#include "ffl/gl.h"
#include "ffl/glsl.h"

namespace ffl::live {

// FFL_LIGHTING, read once: per-vertex (the default), per-fragment, cpu (ffl's CPU reference
// lights, the driver rasterises) or off (every call goes to the driver, for A/B runs).
enum class LiveMode { PerVertex, PerFragment, Cpu, Off };
LiveMode live_mode();

// A compatibility context keeps GL's fixed fragment stage and takes every state call as well
// (ffl shadows them into it); a core or ES context has neither, and ffl supplies the program.
enum class Profile { Compatibility, Core, Es };

// What FFL_LOG=1 prints at exit.
struct LiveStats {
  // driver_draws: lit primitives left to the driver (LiveContext::driver_draws); unlit ones
  // apart, which a compatibility driver's fixed function draws as ffl would.
  std::atomic<std::uint64_t> draws{0}, vertices{0}, driver_draws{0}, unlit_driver_draws{0}, programs{0}, uniform_uploads{0};
  std::atomic<std::uint64_t> frames{0}, programs_after_first_frame{0};  // frames: buffer swaps
  std::mutex mutex;
  std::set<std::vector<std::uint64_t>> keys;       // distinct keys drawn
  std::map<std::string, std::uint64_t> forwarded;  // calls passed to the driver, by name
  void forward(const char* name);
  void key(const ShadingKey& key);
};
LiveStats& stats();

class LiveApi;
class LiveDrawer;
struct TextureUnit0;

// Texture units 1 to 3's coordinates, one entry a captured vertex.
using OtherTexcoords = std::vector<std::array<glm::vec4, 3>>;

// What ffl's programs take from a compatibility driver's fixed-function state: what its fixed
// fragment stage reads of the vertex outputs (the texture units that texture and how their
// coordinates are generated, fog, user clip planes), for the vertex stage per vertex; and the
// steps of that stage which ffl's fragment shader takes on per fragment (fog, alpha test).
struct DriverFixedFunction {
  GlslOptions::FixedFragmentReads reads;
  GlslOptions::FixedFragmentStage stage;
  friend bool operator==(const DriverFixedFunction&, const DriverFixedFunction&) = default;
};

// ffl's state for one GL context, with what it tracks of the program's own GL use.
class LiveContext final : public VertexListener, public ListPrimitiveHandler {
 public:
  explicit LiveContext(Profile profile);
  ~LiveContext() override;
  LiveContext(const LiveContext&) = delete;
  LiveContext& operator=(const LiveContext&) = delete;

  FflContext* capi() const { return capi_; }
  Context& context();
  Profile profile() const { return profile_; }

  // The program's own shader program and buffers: while one of its programs is in use, or an
  // array ffl would read lives in a buffer object, its draws go to the driver.
  GLuint app_program = 0, app_array_buffer = 0, app_element_buffer = 0;
  bool array_in_buffer[4] = {false, false, false, false};  // vertex, normal, colour, texture coordinates
  // Texture unit 0 as the program set it, for the drawer: the units glActiveTexture and
  // glClientActiveTexture select (ffl takes texture enables, coordinates and the environment
  // for unit 0 only), and unit 0's GL_TEXTURE_ENV_MODE. Whether GL_TEXTURE_2D is on is ffl's
  // Context's (glEnable, display lists and glPushAttrib keep it).
  GLenum active_texture = 0, client_active_texture = 0;  // unit numbers, 0 for GL_TEXTURE0
  GLenum texture_env_mode0 = 0x2100;                     // GL_MODULATE
  // Unit 0's mode as each glPushAttrib on ffl's stack found it, with the mask: glPopAttrib of
  // GL_TEXTURE_BIT puts it back (the driver keeps its own, a compatibility context's).
  std::vector<std::pair<GLbitfield, GLenum>> pushed_env_modes;
  bool first_vertex_convention = false;                   // glProvokingVertex(GL_FIRST_VERTEX_CONVENTION)
  bool arrays_need_driver() const;
  // The current coordinates of texture units 1 to 3 (glMultiTexCoord, as the call runs), which
  // each vertex of a lit primitive carries from the first call on (captured_other_texcoords).
  void set_other_texcoord(GLenum unit, const glm::vec4& coord);
  // After a compatibility driver's glPopAttrib, which may put them back: read again from it.
  void reread_other_texcoords();
  // Whether the driver draws a primitive begun now, whole, in a compatibility context: while the
  // program's own shader program is in use (it lights and shades), and with lighting off,
  // where GL's fixed function is all there is to draw and the driver has every attribute ffl
  // does not keep (the other texture units' coordinates, secondary colours, fog coordinates,
  // edge flags).
  bool driver_draws(const Context& ctx) const;

  // Compatibility contexts: the driver's fixed-function state that ffl's programs follow
  // (DriverFixedFunction), asked of it. Asked again only after a call that may change it has
  // called fixed_function_changed.
  const DriverFixedFunction& fixed_function();
  void fixed_function_changed() { fixed_function_known_ = false; }
  // GL_FOG, GL_ALPHA_TEST, a clip plane, a texture target or a coordinate's generation: an
  // enable that fixed_function depends on.
  static bool fixed_function_enable(GLenum cap);

  // glGetError in call order over ffl's flag and the driver's: when a call through ffl makes
  // ffl's flag go from clear to set, an error the driver already held came first, and is kept
  // to be returned before ffl's. `before` is errors_recorded() from before the call.
  std::uint64_t errors_recorded();
  void note_errors(std::uint64_t before);
  // The driver's error that came before ffl's (then cleared), or GL_NO_ERROR.
  GLenum take_earlier_driver_error();
  void ffl_error_taken() { ffl_error_pending_ = false; }

  // VertexListener: a primitive is drawn as soon as it ends.
  void on_begin(const Context& ctx, GLenum mode) override;
  void on_vertex(const Context& ctx, const glm::vec4& object_position) override;
  void on_end(const Context& ctx) override;
  // ListPrimitiveHandler (compatibility contexts, lit by ffl's programs): a display list's
  // primitive is drawn from buffers of its own after its first run.
  bool draw_kept(const ListPrimitive& p) override;
  bool draw_kept_run(std::span<const ListPrimitive> members) override;
  void forget(std::uint64_t list) override;

 private:
  Profile profile_;
  Capture capture_;
  CaptureListener recorder_{capture_};
  std::unique_ptr<LiveDrawer> drawer_;
  LiveApi* api_ = nullptr;  // owned by capi_
  bool ffl_error_pending_ = false;
  bool fixed_function_known_ = false;
  TextureUnit0 texture_unit0();  // unit 0 as a draw takes it now
  std::optional<ListPrimitive> keeping_;  // the list primitive whose calls run now, kept at its end
  std::array<glm::vec4, 3> other_texcoords_{glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1)};
  bool other_texcoords_used_ = false;
  OtherTexcoords captured_other_texcoords_;  // units 1 to 3 for each vertex of capture_, once used
  DriverFixedFunction fixed_function_;
  GLenum earlier_driver_error_ = 0;
  FflContext* capi_ = nullptr;
};

// The context ffl follows on this thread (null: none current, or FFL_LIGHTING=off), made
// current with the GL context `handle` (a GLXContext or EGLContext); null handle: none.
LiveContext* current();
void make_current(const void* handle);
void forget_context(const void* handle);

// Texture unit 0 at a primitive's end: GL_TEXTURE_2D, the environment mode, the texture matrix,
// and where ffl's fragment shader textures, the base format of the bound texture.
struct TextureUnit0 {
  bool enabled;
  GLenum env_mode;
  glm::mat4 matrix;
  TextureBase base = TextureBase::Rgba;
  friend bool operator==(const TextureUnit0&, const TextureUnit0&) = default;
};

// Draws captured primitives into the current GL context, restoring what it binds.
class LiveDrawer {
 public:
  LiveDrawer(Profile profile, LiveMode mode);
  ~LiveDrawer();
  // `fixed`: compatibility contexts, the driver's fixed-function state (LiveContext). `keep`:
  // the display-list primitive that `prim` is, to be drawn from buffers of its own from now on.
  // `other`: units 1 to 3's coordinates for each of capture's vertices, or null where the
  // program has given none (the driver's current ones then serve).
  void draw(const Capture& capture, const CapturedPrimitive& prim, const TextureUnit0& texture,
            const DriverFixedFunction& fixed, const ListPrimitive* keep, const OtherTexcoords* other);
  // Draws the list primitive `p` from its own buffers under `ctx`'s state, if it was kept and
  // inherits the same attributes from `ctx` as then; false if the list must run its calls.
  bool draw_kept(const ListPrimitive& p, const Context& ctx, const TextureUnit0& texture,
                 const DriverFixedFunction& fixed);
  // Draws a run of kept list primitives (ListPrimitiveHandler::draw_kept_run) in one draw of
  // triangles, where that draws the same; false if the list must go primitive by primitive.
  bool draw_kept_run(std::span<const ListPrimitive> members, const Context& ctx, const TextureUnit0& texture,
                     const DriverFixedFunction& fixed, bool first_vertex_convention);
  void forget(std::uint64_t list);  // the list's kept primitives and their buffers

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ffl::live

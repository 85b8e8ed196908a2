// State stage: GL's display lists (GL 2.1 section 5.4) in front of any GlApi. While a list is
// being compiled each call is recorded, with its array arguments copied, instead of (GL_COMPILE)
// or as well as (GL_COMPILE_AND_EXECUTE) reaching the target; glCallList replays the recorded
// calls into the target, so state calls in a list take effect when it is called, under the state
// current then. ffl's Context, the C API and the call-script replayer (into Context or Mesa) all
// draw through one of these. A front end that keeps a list's vertices drawn, as a GL driver keeps
// them in buffers, may draw a list's plain primitives itself (ListPrimitiveHandler).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "ffl/gl_api.h"
#include "ffl/vertex_arrays.h"

namespace ffl {

// A primitive of a display list whose calls between glBegin and glEnd only set the current
// normal, colour or texture coordinates and emit vertices: each run of the list draws the same
// vertices, but for the attributes its first vertex takes from before the glBegin.
struct ListPrimitive {
  std::uint64_t list = 0;   // the list's definition: a new number at each glNewList
  std::uint32_t index = 0;  // which such primitive of the list it is, from 0
  GLenum mode = 0;
  std::uint32_t vertices = 0;
  // Set by no call before its first vertex.
  bool inherits_normal = false, inherits_color = false, inherits_texcoord = false;
};

// A front end that keeps list primitives drawn (the live libGL keeps each one's vertex buffer):
// when a list reaches one, draw_kept may draw it itself, and the list then skips its calls.
class ListPrimitiveHandler {
 public:
  virtual ~ListPrimitiveHandler() = default;
  // True when the handler drew `p`. False: the primitive's calls run, into the target.
  virtual bool draw_kept(const ListPrimitive& p) = 0;
  // A run of two or more list primitives with only attribute calls between them (no state
  // changes), as a list reaches it. Here each member's inherits_* flags say what its first
  // vertex takes from before the run's first glBegin (an attribute set earlier in the run is
  // the list's own). True when the handler drew them all, in one draw if it likes; false: the
  // list goes on primitive by primitive (draw_kept for each).
  virtual bool draw_kept_run(std::span<const ListPrimitive> members) {
    (void)members;
    return false;
  }
  // The list definition `list` is gone (deleted, or compiled anew).
  virtual void forget(std::uint64_t list) = 0;
};

class DisplayListApi final : public GlApi {
 public:
  // GL_MAX_LIST_NESTING: GL 2.1 requires at least 64, Mesa's value. A call deeper than this
  // is ignored, which also ends a list that calls itself.
  static constexpr int kMaxNesting = 64;
  // Lists that call lists more than once can multiply: a list calling itself twice would run
  // 2^64 calls. GL sets no bound; ffl stops an outermost glCallList after this many recorded
  // calls with GL_OUT_OF_MEMORY (the state is then undefined, as GL says of that error).
  static constexpr std::uint64_t kMaxExecutedCalls = std::uint64_t(1) << 24;
  // A caller that must finish quickly (a fuzzer) lowers the bound; the default is the above.
  void set_executed_call_limit(std::uint64_t limit) { executed_call_limit_ = limit; }
  // glCallLists copies its names: more than this many is GL_OUT_OF_MEMORY.
  static constexpr GLsizei kMaxCallListsNames = GLsizei(1) << 26;

  explicit DisplayListApi(GlApi& target) : target_(target) {}
  DisplayListApi(const DisplayListApi&) = delete;
  DisplayListApi& operator=(const DisplayListApi&) = delete;

  // --- The list calls. GenLists, DeleteLists and IsList run at once even while compiling, as
  // GL says; CallList, CallLists and ListBase are compiled like any other call. ---
  GLuint GenLists(GLsizei range);
  void NewList(GLuint list, GLenum mode);
  void EndList();
  void CallList(GLuint list);
  // `type` is GL_BYTE ... GL_FLOAT or GL_2_BYTES, GL_3_BYTES, GL_4_BYTES; `lists` holds n names.
  void CallLists(GLsizei n, GLenum type, const void* lists);
  void ListBase(GLuint base);
  void DeleteLists(GLuint list, GLsizei range);
  GLboolean IsList(GLuint list);
  // glGetIntegerv of GL_LIST_BASE, GL_LIST_INDEX, GL_LIST_MODE and GL_MAX_LIST_NESTING; false
  // (and nothing written) for any other name.
  bool get_list_state(GLenum pname, GLint* value) const;

  bool compiling() const { return compiling_ != nullptr; }
  // The client's vertex arrays: their draws issue through this layer (a draw inside a list is
  // compiled with its data), their state is never compiled.
  VertexArrays& arrays() { return arrays_; }
  // While off, glVertex and glClear reach the target from no call and no list (glBegin and
  // glEnd still do, so GL's errors stay): replay() draws only the frames a script asks for.
  void set_drawing(bool on) { drawing_ = on; }
  // Records a GL error of the front end's own (a null pointer, a bad count), merged with the
  // target's as one GL error flag: the first error stays until GetError.
  void record_error(GLenum error);
  std::uint64_t errors_recorded() const { return errors_recorded_; }  // how many record_error saw
  // A call of another API that belongs in the list as GL would keep it (the live libGL's driver
  // calls that ffl does not model: glBindTexture, glTexParameter, ...): recorded while
  // compiling, and run as the list runs; run at once otherwise.
  void foreign(std::function<void()> call);
  // Null (the default): every call of a list runs. A skipped primitive leaves the current
  // normal, colour and texture coordinates as its calls would.
  void set_primitive_handler(ListPrimitiveHandler* handler) { handler_ = handler; }

  // --- GlApi: recorded while compiling, passed to the target while executing. ---
  void Enable(GLenum cap) override;
  void Disable(GLenum cap) override;
  void Lightf(GLenum light, GLenum pname, GLfloat param) override;
  void Lighti(GLenum light, GLenum pname, GLint param) override;
  void Lightfv(GLenum light, GLenum pname, const GLfloat* params) override;
  void Lightiv(GLenum light, GLenum pname, const GLint* params) override;
  void Materialf(GLenum face, GLenum pname, GLfloat param) override;
  void Materiali(GLenum face, GLenum pname, GLint param) override;
  void Materialfv(GLenum face, GLenum pname, const GLfloat* params) override;
  void Materialiv(GLenum face, GLenum pname, const GLint* params) override;
  void LightModelf(GLenum pname, GLfloat param) override;
  void LightModeli(GLenum pname, GLint param) override;
  void LightModelfv(GLenum pname, const GLfloat* params) override;
  void LightModeliv(GLenum pname, const GLint* params) override;
  void ColorMaterial(GLenum face, GLenum mode) override;
  void ShadeModel(GLenum mode) override;
  void FrontFace(GLenum mode) override;
  void MatrixMode(GLenum mode) override;
  void LoadIdentity() override;
  void LoadMatrixf(const GLfloat* m) override;
  void LoadMatrixd(const GLdouble* m) override;
  void MultMatrixf(const GLfloat* m) override;
  void MultMatrixd(const GLdouble* m) override;
  void PushMatrix() override;
  void PopMatrix() override;
  void Translatef(GLfloat x, GLfloat y, GLfloat z) override;
  void Rotatef(GLfloat angle_degrees, GLfloat x, GLfloat y, GLfloat z) override;
  void Scalef(GLfloat x, GLfloat y, GLfloat z) override;
  void Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override;
  void Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override;
  void Begin(GLenum mode) override;
  void End() override;
  void Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) override;
  void IndexedVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w, std::uint32_t element) override;
  void Normal3f(GLfloat x, GLfloat y, GLfloat z) override;
  void TexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) override;
  void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override;
  void PushAttrib(GLbitfield mask) override;
  void PopAttrib() override;
  void Map1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) override;
  void Map2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride,
             GLint vorder, const GLfloat* points) override;
  void MapGrid1f(GLint n, GLfloat u1, GLfloat u2) override;
  void MapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) override;
  void EvalCoord1f(GLfloat u) override;
  void EvalCoord2f(GLfloat u, GLfloat v) override;
  void EvalPoint1(GLint i) override;
  void EvalPoint2(GLint i, GLint j) override;
  void EvalMesh1(GLenum mode, GLint i1, GLint i2) override;
  void EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) override;
  void Viewport(GLint x, GLint y, GLsizei width, GLsizei height) override;
  void DepthFunc(GLenum func) override;
  void DepthMask(GLboolean flag) override;
  void CullFace(GLenum mode) override;
  void PolygonMode(GLenum face, GLenum mode) override;
  void Scissor(GLint x, GLint y, GLsizei width, GLsizei height) override;
  void PointSize(GLfloat size) override;
  void LineWidth(GLfloat width) override;
  void PolygonOffset(GLfloat factor, GLfloat units) override;
  void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override;
  void ClearDepth(GLdouble depth) override;
  void GetFloatv(GLenum pname, GLfloat* params) override { target_.GetFloatv(pname, params); }
  void Clear(GLbitfield mask) override;
  GLenum GetError() override;  // never compiled

 private:
  using Command = std::function<void(GlApi&)>;
  // What a stretch of a list's attribute calls leaves current: the last value each kind set.
  struct LastAttributes {
    glm::vec4 normal{0.0f}, color{0.0f}, texcoord{0.0f};
    bool normal_set = false, color_set = false, texcoord_set = false;
    void take(const LastAttributes& later);  // `later` follows this stretch
    void apply(GlApi& gl) const;
  };
  // A ListPrimitive with where its calls are in the list, and what its attribute calls leave.
  struct KeptPrimitive {
    ListPrimitive primitive;
    std::size_t begin = 0, end = 0;  // the glBegin and glEnd commands
    LastAttributes last;
  };
  // Kept primitives that follow each other with only attribute calls between: the commands
  // from the first one's glBegin to the last one's glEnd, and what their attribute calls leave.
  struct KeptRun {
    std::vector<ListPrimitive> members;  // inherits_*: from before the run
    std::size_t begin = 0, end = 0;
    LastAttributes last;
    LastAttributes pending;  // set since the last member's glEnd: the run's once a member follows
  };
  struct List {
    std::vector<Command> commands;
    std::vector<KeptPrimitive> primitives;  // in the order of their glBegin
    std::vector<KeptRun> runs;              // in order; each of two or more primitives
    std::uint64_t id = 0;
  };
  // What a recorded call is, for finding the list's kept primitives while it is compiled.
  enum class CallKind { Other, Begin, End, Vertex, Normal, Color, TexCoord };

  // Records `command` into the list being compiled, and runs it on the target unless the list
  // is GL_COMPILE. `kind` and `value` (an attribute call's values) describe it.
  template <class F>
  void issue(F&& command, CallKind kind = CallKind::Other, glm::vec4 value = glm::vec4(0.0f));
  void note_compiled(CallKind kind, const glm::vec4& value);
  void extend_run(const KeptPrimitive& kept);
  void close_run();
  void forget(const List& list);
  void execute(GLuint list);
  void call_lists(const std::vector<GLuint>& offsets);
  // GL rejects the list calls between glBegin and glEnd; this mirrors the target's own rule
  // (glBegin opens a primitive when none is open, glEnd closes it) as executed.
  bool reject_inside_begin_end();
  void track_begin(GLenum mode);

  GlApi& target_;
  VertexArrays arrays_;
  std::map<GLuint, List> lists_;    // every name in use; GenLists makes empty ones
  GLuint highest_name_ = 0;         // names are handed out above every name used so far
  std::unique_ptr<List> compiling_; // the list between NewList and EndList
  GLuint compiling_name_ = 0;
  bool compile_and_execute_ = false;
  GLuint list_base_ = 0;
  int depth_ = 0;                   // glCallList nesting now executing
  std::uint64_t executed_ = 0;      // recorded calls run by the outermost glCallList so far
  std::uint64_t executed_call_limit_ = kMaxExecutedCalls;
  ListPrimitiveHandler* handler_ = nullptr;
  std::uint64_t next_list_id_ = 1;
  KeptPrimitive open_;                 // the primitive being compiled, while open_valid_:
  bool open_valid_ = false;            // it can still be kept
  bool open_vertex_seen_ = false;
  KeptRun run_;                        // the run being compiled, while run_open_: its last
  bool run_open_ = false;              // command is a kept glEnd or an attribute call
  bool compiling_inside_ = false;      // between a compiled glBegin and glEnd
  bool inside_begin_end_ = false;
  bool drawing_ = true;
  GLenum error_ = gl::NO_ERROR;
  std::uint64_t errors_recorded_ = 0;
};

}  // namespace ffl

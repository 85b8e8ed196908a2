// Fuzz target: the call-script parser and replayer, then every lighting path on what the script
// drew. Any input must parse or fail with a located error, and replay and light without UB.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ffl/batch.h"
#include "ffl/capture.h"
#include "ffl/cpu.h"
#include "ffl/script.h"

namespace {

// A script of a few kilobytes can ask for billions of vertices (a GLUT sphere of 4096 slices and
// stacks, lists that call lists), which is correct and only slow. The fuzzer looks for faults,
// not for slow inputs, so the replay stops at a work budget: this many vertices, and a bounded
// number of calls per glCallList. GLUT shapes build their rings before they draw, so their
// valid tessellation counts are cut to kMaxFuzzedTessellation first.
constexpr std::size_t kVertexBudget = std::size_t(1) << 18;
constexpr std::uint64_t kListCallBudget = std::uint64_t(1) << 16;
constexpr double kMaxFuzzedTessellation = 256;
struct BudgetSpent {};

void cut_tessellations(ffl::Script& script) {
  for (ffl::ScriptCall& call : script.calls) {
    const std::string_view name = call.name;
    if (!name.starts_with("glut")) continue;
    const std::size_t first = name.ends_with("Sphere") ? 1 : name.ends_with("Cone") || name.ends_with("Cylinder") || name.ends_with("Torus") ? 2 : 0;
    for (std::size_t i = first; first > 0 && i < first + 2 && i < call.args.size(); ++i)
      for (double& v : call.args[i].values)
        if (v > kMaxFuzzedTessellation && v <= 4096) v = kMaxFuzzedTessellation;  // larger ones stay errors
  }
}

// Captures the first kKept vertices only, and ends the replay (throws BudgetSpent) after
// kVertexBudget.
class BoundedCapture final : public ffl::VertexListener {
 public:
  static constexpr std::size_t kKept = 512;
  explicit BoundedCapture(ffl::Capture& out) : inner_(out), out_(out) {}
  void on_begin(const ffl::Context& c, ffl::GLenum mode) override {
    if (out_.vertices.size() < kKept) inner_.on_begin(c, mode);
  }
  void on_vertex(const ffl::Context& c, const glm::vec4& p) override {
    if (++seen_ > kVertexBudget) throw BudgetSpent{};
    if (out_.vertices.size() < kKept) inner_.on_vertex(c, p);
  }

 private:
  ffl::CaptureListener inner_;
  ffl::Capture& out_;
  std::size_t seen_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ffl::ParseResult parsed = ffl::parse_script(text, "fuzz.glc");
  for (const ffl::Diagnostic& n : parsed.notes) (void)n.format();
  if (parsed.error) {
    if (parsed.error->format().empty()) __builtin_trap();
    return 0;
  }
  cut_tessellations(parsed.script);
  ffl::Context ctx;
  ffl::Capture capture;
  BoundedCapture listener(capture);
  ctx.set_vertex_listener(&listener);
  try {
    const ffl::ReplayResult replayed = ffl::replay(parsed.script, ctx, {.list_call_limit = kListCallBudget});
    for (const ffl::Diagnostic& w : replayed.warnings) (void)w.format();
  } catch (const BudgetSpent&) {
    // The vertices captured so far are lit below all the same.
  }
  // Light a bounded number of vertices in every precision and tier.
  const std::size_t n = std::min<std::size_t>(capture.vertices.size(), BoundedCapture::kKept);
  for (std::size_t i = 0; i < n; ++i) {
    const ffl::CapturedVertex& v = capture.vertices[i];
    const ffl::LightingState& s = capture.states[v.state];
    ffl::light_vertex(s, ffl::VertexInput<float>{v.position, v.normal, v.color, v.modelview});
    ffl::light_vertex(s, ffl::VertexInput<long double>{ffl::Vec4<long double>(v.position),
                                                       ffl::Vec3<long double>(v.normal),
                                                       ffl::Vec4<long double>(v.color),
                                                       ffl::Mat4<long double>(v.modelview)},
                      {.match_mesa = true});
  }
  if (n > 0) {
    std::vector<float> pos, nrm, col, out(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const ffl::CapturedVertex& v = capture.vertices[i];
      pos.insert(pos.end(), {v.position.x, v.position.y, v.position.z, v.position.w});
      nrm.insert(nrm.end(), {v.normal.x, v.normal.y, v.normal.z});
      col.insert(col.end(), {v.color.r, v.color.g, v.color.b, v.color.a});
    }
    for (ffl::Tier tier : {ffl::Tier::Double, ffl::Tier::Exact, ffl::Tier::Fast}) {
      ffl::BatchLighter lighter;
      lighter.prepare(capture.states.front(), capture.vertices.front().modelview, tier);
      lighter.run(ffl::BatchInput::aos(n, pos.data(), 4, nrm.data(), col.data()), ffl::BatchOutput{out.data()});
    }
  }
  return 0;
}

// Per-vertex shading for both sides of the comparison (`ffl shade`, the [mesa] tests).
#include "render/shade.h"

#include <algorithm>
#include <cmath>

#include "ffl/batch.h"
#include "ffl/context.h"
#include "render/osmesa_reference.h"

namespace ffl {
namespace {

template <class T>
ShadeRow light_one(const LightingState& state, const glm::vec4& position, const glm::vec3& normal,
                   const glm::vec4& color, const glm::mat4& modelview, const ReferenceOptions& options) {
  VertexInput<T> in;
  in.position = Vec4<T>(position);
  in.normal = Vec3<T>(normal);
  in.color = Vec4<T>(color);
  in.modelview = Mat4<T>(modelview);
  const LitColors<T> c = light_vertex(state, in, options);
  return {glm::dvec4(c.front_primary), glm::dvec4(c.back_primary), glm::dvec3(c.front_secondary),
          glm::dvec3(c.back_secondary), true};
}

ShadeRow light_one_batch(Tier tier, const LightingState& state, const glm::vec4& position, const glm::vec3& normal,
                         const glm::vec4& color, const glm::mat4& modelview) {
  BatchLighter lighter;  // planned per vertex: scripts are small, and the state may change anywhere
  lighter.prepare(state, modelview, tier);
  float fp[4], bp[4], fs[4], bs[4];
  BatchInput in = BatchInput::aos(1, &position.x, 4, &normal.x, &color.x);
  lighter.run(in, BatchOutput{fp, bp, fs, bs});
  return {glm::dvec4(fp[0], fp[1], fp[2], fp[3]), glm::dvec4(bp[0], bp[1], bp[2], bp[3]),
          glm::dvec3(fs[0], fs[1], fs[2]), glm::dvec3(bs[0], bs[1], bs[2]), true};
}

// Lights each vertex with the context's state at the moment it is specified.
class StreamingShader final : public VertexListener {
 public:
  StreamingShader(Precision precision, const ReferenceOptions& options, const RowSink& sink)
      : precision_(precision), options_(options), sink_(sink) {}
  void on_vertex(const Context& ctx, const glm::vec4& p) override {
    const glm::vec3& n = ctx.current_normal();
    const glm::vec4& c = ctx.current_color();
    switch (precision_) {
      case Precision::Exact: return sink_(light_one<float>(ctx.state(), p, n, c, ctx.modelview(), options_));
      case Precision::Fast: return sink_(light_one_batch(Tier::Fast, ctx.state(), p, n, c, ctx.modelview()));
      case Precision::BatchExact: return sink_(light_one_batch(Tier::Exact, ctx.state(), p, n, c, ctx.modelview()));
      case Precision::BatchDouble: return sink_(light_one_batch(Tier::Double, ctx.state(), p, n, c, ctx.modelview()));
      case Precision::Double: return sink_(light_one<double>(ctx.state(), p, n, c, ctx.modelview(), options_));
      case Precision::LongDouble:
        return sink_(light_one<long double>(ctx.state(), p, n, c, ctx.modelview(), options_));
    }
  }

 private:
  Precision precision_;
  ReferenceOptions options_;
  const RowSink& sink_;
};

double max_abs(const glm::dvec4& a, const glm::dvec4& b) {
  double m = 0;
  for (int i = 0; i < 4; ++i) m = std::max(m, std::isnan(a[i]) != std::isnan(b[i]) ? INFINITY : std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

ShadeRun shade_ffl(const Script& script, Precision precision, const ReferenceOptions& options, const RowSink& sink) {
  ShadeRun run;
  Context ctx;
  ctx.set_match_mesa(options.match_mesa);
  StreamingShader shader(precision, options, sink);
  ctx.set_vertex_listener(&shader);
  ReplayResult replayed = replay(script, ctx, ReplayOptions{options.match_mesa});
  run.warnings = std::move(replayed.warnings);
  run.error = std::move(replayed.error);
  return run;
}

ShadeRun shade_ffl(const Script& script, Precision precision, const ReferenceOptions& options) {
  std::vector<ShadeRow> rows;
  ShadeRun run = shade_ffl(script, precision, options, [&](const ShadeRow& r) { rows.push_back(r); });
  if (!run.error) run.rows = std::move(rows);
  return run;
}

ShadeRun shade_osmesa(const Script& script, const RowSink& sink) {
  ShadeRun run;
  OsmesaContext context;
  if (!context.ok()) {
    run.error = Diagnostic{Diagnostic::Severity::Error, script.file, {0, 0}, false, "could not create an OSMesa context"};
    return run;
  }
  FeedbackRecorder recorder([&](const ReferenceVertex& v) {
    sink({glm::dvec4(v.front), glm::dvec4(v.back), glm::dvec3(0), glm::dvec3(0), false});
  });
  ReplayResult replayed = replay(script, recorder);
  run.warnings = std::move(replayed.warnings);
  run.error = std::move(replayed.error);
  if (!recorder.failure().empty() && !run.error)
    run.error = Diagnostic{Diagnostic::Severity::Error, script.file, {0, 0}, false, "OSMesa feedback: " + recorder.failure()};
  return run;
}

ShadeRun shade_osmesa(const Script& script) {
  std::vector<ShadeRow> rows;
  ShadeRun run = shade_osmesa(script, [&](const ShadeRow& r) { rows.push_back(r); });
  run.rows = std::move(rows);
  return run;
}

ShadeDiff diff_rows(const std::vector<ShadeRow>& a, const std::vector<ShadeRow>& b) {
  ShadeDiff d;
  d.same_row_count = a.size() == b.size();
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const double p = std::max(max_abs(a[i].front, b[i].front), max_abs(a[i].back, b[i].back));
    if (p > d.max_primary) {
      d.max_primary = p;
      d.worst_row = i;
    }
    if (a[i].has_secondary && b[i].has_secondary)
      d.max_secondary = std::max({d.max_secondary, max_abs(glm::dvec4(a[i].front_secondary, 0), glm::dvec4(b[i].front_secondary, 0)),
                                  max_abs(glm::dvec4(a[i].back_secondary, 0), glm::dvec4(b[i].back_secondary, 0))});
  }
  return d;
}

}  // namespace ffl

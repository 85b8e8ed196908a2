// Tool back end: `ffl shade` for both sides of the comparison.
#include "shade.h"

#include <algorithm>
#include <cmath>

#include "osmesa_reference.h"

namespace ffl {
namespace {

template <class T>
ShadeRow light_captured(const Capture& capture, const CapturedVertex& v, const ReferenceOptions& options) {
  VertexInput<T> in;
  in.position = Vec4<T>(v.position);
  in.normal = Vec3<T>(v.normal);
  in.color = Vec4<T>(v.color);
  in.modelview = Mat4<T>(v.modelview);
  const LitColors<T> c = light_vertex(capture.states[v.state], in, options);
  return {glm::dvec4(c.front_primary), glm::dvec4(c.back_primary), glm::dvec3(c.front_secondary),
          glm::dvec3(c.back_secondary), true};
}

double max_abs(const glm::dvec4& a, const glm::dvec4& b) {
  double m = 0;
  for (int i = 0; i < 4; ++i) m = std::max(m, std::isnan(a[i]) != std::isnan(b[i]) ? INFINITY : std::abs(a[i] - b[i]));
  return std::isnan(m) ? 0 : m;
}

}  // namespace

std::vector<ShadeRow> shade_capture(const Capture& capture, Precision precision, const ReferenceOptions& options) {
  std::vector<ShadeRow> rows;
  rows.reserve(capture.vertices.size());
  for (const CapturedVertex& v : capture.vertices) {
    switch (precision) {
      case Precision::Exact: rows.push_back(light_captured<float>(capture, v, options)); break;
      case Precision::Double: rows.push_back(light_captured<double>(capture, v, options)); break;
      case Precision::LongDouble: rows.push_back(light_captured<long double>(capture, v, options)); break;
    }
  }
  return rows;
}

ShadeRun shade_ffl(const Script& script, Precision precision, const ReferenceOptions& options) {
  ShadeRun run;
  Context ctx;
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  ReplayResult replayed = replay(script, ctx);
  run.warnings = std::move(replayed.warnings);
  run.error = std::move(replayed.error);
  if (!run.error) run.rows = shade_capture(capture, precision, options);
  return run;
}

ShadeRun shade_osmesa(const Script& script) {
  ShadeRun run;
  OsmesaContext context;
  if (!context.ok()) {
    run.error = Diagnostic{Diagnostic::Severity::Error, script.file, {0, 0}, false, "could not create an OSMesa context"};
    return run;
  }
  FeedbackRecorder recorder;
  ReplayResult replayed = replay(script, recorder);
  run.warnings = std::move(replayed.warnings);
  run.error = std::move(replayed.error);
  if (!recorder.failure().empty() && !run.error)
    run.error = Diagnostic{Diagnostic::Severity::Error, script.file, {0, 0}, false, "OSMesa feedback: " + recorder.failure()};
  for (const ReferenceVertex& v : recorder.vertices())
    run.rows.push_back({glm::dvec4(v.front), glm::dvec4(v.back), glm::dvec3(0), glm::dvec3(0), false});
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

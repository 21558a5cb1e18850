#include "core/scenario/sweep_settings.hpp"

#include <algorithm>

namespace strand {

namespace {

/// A probe the block names must be one of the scenario's.
void require_probe(const Params& p, const std::string& key, const std::string& name,
                   const std::vector<ProbeSpec>& probes) {
  std::string known;
  for (const ProbeSpec& probe : probes) {
    if (probe.name == name) return;
    known += (known.empty() ? "" : ", ") + probe.name;
  }
  throw p.error(key, "unknown probe '" + name + "'; probes: " + (known.empty() ? "(none)" : known));
}

}  // namespace

ParamSchema sweep_report_schema() {
  ParamSchema s;
  s.text_list("final", "probes whose last value is a column each, named after the probe").optional();
  s.text("peak", "the probe whose |value| gives max_abs_P, max_abs_P_after, P_growth and stops a growing run")
      .optional();
  return s;
}

SweepReport read_sweep_report(const ScenarioDocument& doc, const std::vector<ProbeSpec>* probes) {
  const YAML::Node block = doc.root().IsMap() ? doc.root()["sweep"] : YAML::Node();
  const Params p = validate_params(sweep_report_schema(), block, "sweep", doc);
  SweepReport report;
  if (p.has("final")) report.final = p.text_list("final");
  if (p.has("peak")) report.peak = p.text("peak");
  for (auto i = report.final.begin(); i != report.final.end(); ++i)
    if (std::find(report.final.begin(), i, *i) != i) throw p.error("final", "probe '" + *i + "' is listed twice");
  if (probes) {
    for (const std::string& name : report.final) require_probe(p, "final", name, *probes);
    if (report.peak) require_probe(p, "peak", *report.peak, *probes);
  }
  return report;
}

}  // namespace strand

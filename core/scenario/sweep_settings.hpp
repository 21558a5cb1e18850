#pragma once
// The keys of a scenario's sweep: block, which names the probes `strand sweep` reports of each
// run (core/analysis/sweep.hpp turns them into sweep.csv columns).
#include <vector>

#include "core/api/params.hpp"
#include "core/scenario/scenario.hpp"

namespace strand {

ParamSchema sweep_report_schema();

/// doc's sweep: block, validated (empty when absent): known keys, each probe named once in
/// `final`. With `probes`, every name must be one of theirs. Throws a located strand::Error.
SweepReport read_sweep_report(const ScenarioDocument& doc, const std::vector<ProbeSpec>* probes = nullptr);

}  // namespace strand

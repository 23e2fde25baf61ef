// summary.json: a run's report as JSON, for scripts and CI (see RunReport).
#pragma once

#include "centric/run_report.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace centric::app {

nlohmann::json summary_json(const RunReport& report);
/// Writes summary_json(report) to `path`; centric::Error naming the path if it cannot.
void write_summary_json(const RunReport& report, const std::string& path);

}  // namespace centric::app

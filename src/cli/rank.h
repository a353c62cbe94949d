#pragma once

#include <ostream>
#include <string>

#include "cli/common.h"
#include "cli/vehicle_options.h"

namespace dampsel::cli {

/// `dampsel rank`: the catalogue ranked by comfort and road holding.
struct RankCliOptions {
  VehicleOptions vehicle;
  std::string db, job;
  std::string weights = "comfort=1,road=1";
  std::string scenarios = "iso8608:B@30,iso8608:C@20,iso8608:D@10,bump:0.05@10";
  int top = 10, pareto = 0, threads = 0;
  double motion_ratio = 1.0, travel_m = 0.08, liftoff_max = 1e-3, max_extrapolation = 0.05;
  bool verify = false, allow_adjuster_extrapolation = false;
  std::string controller = "two-dof";
  verify::ActuatorLimits actuator;  // --force-limit, --power-limit, --actuator-bandwidth
  std::string kinds;                // --kind measured,digitized; empty: every kind
  bool json = false, csv = false;
  std::string html;   // write the HTML report to this file
  bool wide = false;  // the full table instead of 120 columns
};

Command SetupRank(CLI::App& parent, RankCliOptions* options);
int RunRank(const RankCliOptions& options, std::ostream& out);

}  // namespace dampsel::cli

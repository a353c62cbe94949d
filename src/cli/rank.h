#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "cli/common.h"
#include "cli/vehicle_options.h"
#include "rank/ideal.h"
#include "rank/screening.h"

namespace dampsel::cli {

/// `dampsel rank`: the catalogue ranked by comfort and road holding.
struct RankCliOptions {
  VehicleOptions vehicle;
  std::string db, job;
  std::string weights = "comfort=1,road=1";
  std::string scenarios = rank::kDefaultScenarioSpec;
  int top = 10, pareto = 0, threads = 0;
  double motion_ratio = 1.0, travel_m = 0.08, liftoff_max = 1e-3, max_extrapolation = 0.05;
  bool verify = false, allow_adjuster_extrapolation = false;
  std::string controller = "two-dof";
  verify::ActuatorLimits actuator;  // --force-limit, --power-limit, --actuator-bandwidth
  std::string kinds;                // --kind measured,digitized; empty: every kind
  bool json = false, csv = false;
  std::string html;                                                        // write the HTML report to this file
  bool wide = false;                                                       // the full table instead of 120 columns
  bool explain = false;                                                    // the method text below the tables
  std::vector<double> spec_speeds = rank::TargetSpecOptions{}.speeds_mps;  // --spec-speeds
  double band_pct = 100.0 * rank::TargetSpecOptions{}.band;                // --band
  std::string spec;                                                        // --spec FILE (.csv or .json)
};

Command SetupRank(CLI::App& parent, RankCliOptions* options);
int RunRank(const RankCliOptions& options, std::ostream& out);

}  // namespace dampsel::cli

#pragma once

#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>

#include "cli/catalogue_access.h"
#include "cli/common.h"
#include "cli/vehicle_options.h"

namespace dampsel::cli {

/// `dampsel ride`: comfort and road holding of one damper on one road.
struct RideOptions {
  VehicleOptions vehicle;
  DamperChoice damper;
  double stiffness_Npm = NAN;  // NaN: the vehicle's
  double motion_ratio = 1.0;
  double travel_m = 0.08;
  bool bump_stops = false;
  std::string road = "iso8608:C";
  std::string band = "0.011,2.83";
  double speed_mps = 20.0, duration_s = 120.0, dt_s = 1e-3, lead_in_s = NAN;  // lead-in NaN: chosen
  uint64_t seed = 1;
  std::string method = "time";
  std::string csv_path;
  std::string record_path;  // a rig record (schemas/rig-records.md) of the ride
  double noise = 0.0;       // sensor noise of the record, fraction of each channel's r.m.s.
  std::string html;         // the report with the time traces (time method)
  bool json = false;
};

Command SetupRide(CLI::App& parent, RideOptions* options);
int RunRide(const RideOptions& options, std::ostream& out);

}  // namespace dampsel::cli

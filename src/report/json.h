// dampsel's JSON: nlohmann's, with keys kept in the order they are written.
// Each result type has one to_json (report/rank_json.h, report/rig_json.h);
// non-finite numbers are written as null.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace dampsel {

using Json = nlohmann::ordered_json;

namespace report {

/// Shortest round-trip decimal form of v ("null" when not finite), for CSV.
std::string FormatNumber(double v);

}  // namespace report
}  // namespace dampsel

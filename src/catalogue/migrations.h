#pragma once

#include <string>
#include <vector>

namespace dampsel::catalogue {

/// Migration i (0-based) takes the schema from user_version i to i + 1.
struct Migration {
  const char* name;
  const char* sql;
};
/// Embedded from schemas/migrations at build time.
const std::vector<Migration>& Migrations();

}  // namespace dampsel::catalogue

// Rig measurements: `import rig`, `fit` and `match` (schemas/rig-records.md,
// rig/fit.h, rig/match.h).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "cli/common.h"

namespace dampsel::cli {

struct ImportRigOptions {
  std::string file, db, name;
  std::vector<std::string> columns;  // CANONICAL=[-]SOURCE[:UNIT]
  double jitter_tolerance = 0.01;
  bool dry_run = false;
  bool json = false;
};

struct FitOptions {
  std::string run, db;
  std::string model = "asymmetric";
  bool json = false;
  std::string html;  // the report: measured against fitted deflection and force
};

struct MatchOptions {
  std::string run, db;
  std::string model;  // empty: the model of the run's latest usable stored fit, else asymmetric
  int top = 10;
  double motion_ratio = 1.0;
  bool json = false, csv = false;
  std::string html;  // the report: the laws against the reference, the velocity weights
};

Command SetupImportRig(CLI::App& import, ImportRigOptions* options);
Command SetupFit(CLI::App& parent, FitOptions* options);
Command SetupMatch(CLI::App& parent, MatchOptions* options);
int RunImportRig(const ImportRigOptions& options, std::ostream& out);
int RunFit(const FitOptions& options, std::ostream& out);
int RunMatch(const MatchOptions& options, std::ostream& out);

}  // namespace dampsel::cli

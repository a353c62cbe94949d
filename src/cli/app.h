#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace dampsel::cli {

/// The whole command line: parses args (without the program name), runs the
/// chosen subcommand and maps every error to an exit code (see ExitCode).
/// This is the only try/catch of the command layer.
int Main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The solvers' logs (Ceres, through glog) on stderr: errors only, unless
/// verbose (`dampsel -v`).
void SetSolverLogging(bool verbose);

}  // namespace dampsel::cli

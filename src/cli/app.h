#pragma once

#include <exception>
#include <ostream>
#include <string>
#include <vector>

namespace dampsel::cli {

/// The whole command line: parses args (without the program name), runs the
/// chosen subcommand and maps every error to an exit code (see ExitCode).
/// Its try/catch and ReportFailure are the only ones of the command layer.
int Main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The message and exit code of an error that a command threw, by its tier
/// (common/errors.h): a bad input 2, a failed run 1, a defect in dampsel 70.
/// An exception that is not a std::exception is rethrown.
int ReportFailure(const std::exception_ptr& error, std::ostream& err);

/// The solvers' logs (Ceres, through glog) on stderr: errors only, unless
/// verbose (`dampsel -v`).
void SetSolverLogging(bool verbose);

}  // namespace dampsel::cli

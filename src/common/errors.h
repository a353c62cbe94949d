// The three tiers of error, and how the command line reports each
// (cli/app.cpp):
//   std::invalid_argument  a bad input, named with the rule it broke (exit 2);
//   std::runtime_error     the work itself failed: a solver, a file system (exit 1);
//   InternalError          a broken internal invariant: a defect in dampsel, never
//                          the user's input (exit 70, EX_SOFTWARE).
#pragma once

#include <stdexcept>

namespace dampsel {

/// A broken internal invariant, such as a block of the wrong dimensions built
/// by dampsel itself. Not a std::invalid_argument, so that it is never
/// reported as the user's mistake.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace dampsel

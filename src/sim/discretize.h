// Exact discretization of LTI systems for inputs that are linear between
// samples (first-order hold). A step or any piecewise-constant-from-t=0 input
// is a special case, so results do not depend on the step size.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "lti/state_space.h"

namespace dampsel::sim {

/// x[k+1] = Φ·x[k] + Γ0·u[k] + Γ1·u[k+1],  y[k] = C·x[k] + D·u[k].
/// From expm([[A·h, B·h, 0], [0, 0, I], [0, 0, 0]]) = [[Φ, Γa, Γb], …]:
/// Γ1 = Γb and Γ0 = Γa − Γb (triangle-hold equivalent, Franklin & Powell).
struct DiscreteLti {
  Eigen::MatrixXd phi, gamma0, gamma1, c, d;
  double step_s = 0.0;
  int states() const { return static_cast<int>(phi.rows()); }
};

/// Throws std::invalid_argument if step_s is not finite and > 0.
DiscreteLti DiscretizeFirstOrderHold(const lti::StateSpace& g, double step_s);

/// Simulates a single-input system from x(0) = 0 for the input samples u
/// (u[k] = u(k·h)). Returns an (outputs × samples) matrix: column k holds
/// y(k·h). Systems of up to 8 states run a fixed-size kernel that does not
/// allocate inside the loop.
Eigen::MatrixXd SimulateSingleInput(const DiscreteLti& sys, const std::vector<double>& u);

}  // namespace dampsel::sim

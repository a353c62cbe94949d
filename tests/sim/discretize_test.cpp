#include "sim/discretize.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control/rational.h"

namespace dampsel::sim {
namespace {

TEST(Discretize, FirstOrderHoldIsExactForPiecewiseLinearInput) {
  // Double integrator driven by a ramp u = t: y = t³/6 exactly, for any step.
  const lti::StateSpace g = control::Realize(control::Rational{{1.0}, {1.0, 0.0, 0.0}});
  for (double h : {0.3, 0.01}) {
    const DiscreteLti d = DiscretizeFirstOrderHold(g, h);
    std::vector<double> u;
    for (int k = 0; k <= static_cast<int>(std::round(3.0 / h)); ++k) u.push_back(k * h);
    const Eigen::MatrixXd y = SimulateSingleInput(d, u);
    const double t = (static_cast<double>(u.size()) - 1) * h;
    EXPECT_NEAR(y(0, y.cols() - 1), t * t * t / 6.0, 1e-10) << "h = " << h;
  }
}

TEST(Discretize, StepResponseOfAFirstOrderLagDoesNotDependOnTheStep) {
  const lti::StateSpace g = control::Realize(control::Rational{{5.0}, {1.0, 5.0}});  // 5/(s+5)
  for (double h : {0.2, 1e-3}) {
    const int n = static_cast<int>(std::round(1.0 / h));
    const Eigen::MatrixXd y = SimulateSingleInput(DiscretizeFirstOrderHold(g, h), std::vector<double>(n + 1, 1.0));
    EXPECT_NEAR(y(0, n), 1.0 - std::exp(-5.0), 1e-12) << "h = " << h;
  }
}

TEST(Discretize, RejectsNonPositiveStep) {
  const lti::StateSpace g = control::Realize(control::Rational{{1.0}, {1.0, 1.0}});
  EXPECT_THROW(DiscretizeFirstOrderHold(g, 0.0), std::invalid_argument);
  EXPECT_THROW(DiscretizeFirstOrderHold(g, -1e-3), std::invalid_argument);
  EXPECT_THROW(DiscretizeFirstOrderHold(g, NAN), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::sim

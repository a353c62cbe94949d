#include "damper/fit.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <random>

namespace dampsel::damper {
namespace {

double Param(const FitSummary& s, const std::string& name) {
  for (const auto& [n, v] : s.parameters) {
    if (n == name) return v;
  }
  throw std::runtime_error("no parameter " + name);
}

TEST(Fit, BilinearRecoversKnownParametersFromNoisyData) {
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<double> v, f;
  for (double s = 0.005; s <= 0.3; s += 0.005) {
    v.push_back(s);
    f.push_back((s <= 0.062 ? 4000.0 * s : 248.0 + 900.0 * (s - 0.062)) + noise(rng));
  }
  const FitSummary fit = FitBranch(v, f, FitModel::kBilinear);
  ASSERT_TRUE(fit.IsSolutionUsable()) << ToString(fit.termination);
  EXPECT_NEAR(Param(fit, "c_low_Nspm"), 4000.0, 80.0);
  EXPECT_NEAR(Param(fit, "c_high_Nspm"), 900.0, 20.0);
  EXPECT_NEAR(Param(fit, "v_knee_mps"), 0.062, 0.003);
  EXPECT_LT(fit.rms_residual_N, 2.5);
}

TEST(Fit, DigressiveRecoversKnownParameters) {
  std::vector<double> v, f;
  for (double s = 0.01; s <= 1.0; s += 0.01) {
    v.push_back(s);
    f.push_back(5000.0 * s / (1.0 + 4.0 * s));
  }
  const FitSummary fit = FitBranch(v, f, FitModel::kDigressive);
  ASSERT_TRUE(fit.IsSolutionUsable()) << ToString(fit.termination);
  EXPECT_NEAR(Param(fit, "c_Nspm"), 5000.0, 1e-3);
  EXPECT_NEAR(Param(fit, "d_spm"), 4.0, 1e-6);
  EXPECT_LT(fit.rms_residual_N, 1e-6);
  EXPECT_NEAR(fit.Evaluate(0.5), 5000.0 * 0.5 / 3.0, 1e-3);
}

TEST(Fit, RejectsTooFewOrBadPoints) {
  EXPECT_THROW(FitBranch({0.1, 0.2}, {1.0, 2.0}, FitModel::kBilinear), std::invalid_argument);
  EXPECT_THROW(FitBranch({0.1, 0.2, -0.3}, {1.0, 2.0, 3.0}, FitModel::kDigressive), std::invalid_argument);
}

// Ceres' outcome under its own names (what the catalogue and the rig fits
// store), each read back as itself; usable as Ceres' IsSolutionUsable().
TEST(Fit, CeresTerminationsKeepCeresNames) {
  const struct {
    ceres::TerminationType ceres;
    CeresTermination ours;
    bool usable;
  } cases[] = {{ceres::CONVERGENCE, CeresTermination::kConvergence, true},
               {ceres::NO_CONVERGENCE, CeresTermination::kNoConvergence, true},
               {ceres::FAILURE, CeresTermination::kFailure, false},
               {ceres::USER_SUCCESS, CeresTermination::kUserSuccess, true},
               {ceres::USER_FAILURE, CeresTermination::kUserFailure, false}};
  for (const auto& c : cases) {
    EXPECT_EQ(CeresTerminationFromCeres(c.ceres), c.ours);
    EXPECT_EQ(std::string(ToString(c.ours)), ceres::TerminationTypeToString(c.ceres));
    EXPECT_EQ(CeresTerminationFromString(ToString(c.ours)), c.ours);
    ceres::Solver::Summary summary;
    summary.termination_type = c.ceres;
    EXPECT_EQ(IsSolutionUsable(c.ours), summary.IsSolutionUsable()) << ToString(c.ours);
    EXPECT_EQ(IsSolutionUsable(c.ours), c.usable);
  }
  EXPECT_THROW(CeresTerminationFromString("converged"), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::damper

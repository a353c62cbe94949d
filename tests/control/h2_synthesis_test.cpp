#include "control/h2_synthesis.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace dampsel::control {
namespace {

std::string DataPath(const std::string& name) { return std::string(DAMPSEL_TEST_DATA_DIR) + "/control/data/" + name; }

Eigen::MatrixXd ReadRows(std::istream& in, int rows, int cols) {
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) in >> m(i, j);
  return m;
}

// The matrix printed after the line containing `title` in SB10HD.res.
Eigen::MatrixXd ReadResult(const std::string& title, int rows, int cols) {
  std::ifstream in(DataPath("SB10HD.res"));
  std::string line;
  while (std::getline(in, line) && line.find(title) == std::string::npos) {
  }
  return ReadRows(in, rows, cols);
}

TEST(H2Synthesis, SlicotSb10hdPublishedExample) {
  std::ifstream in(DataPath("SB10HD.dat"));
  ASSERT_TRUE(in) << DataPath("SB10HD.dat");
  std::string title;
  std::getline(in, title);
  int n, m, np, ncon, nmeas;
  in >> n >> m >> np >> ncon >> nmeas;
  GeneralizedPlant plant;
  plant.p.a = ReadRows(in, n, n);
  plant.p.b = ReadRows(in, n, m);
  plant.p.c = ReadRows(in, np, n);
  plant.p.d = ReadRows(in, np, m);
  plant.ncon = ncon;
  plant.nmeas = nmeas;
  H2Options options;
  options.reduce_controller = false;  // compare SB10HD's own realization
  options.rank_tolerance = 1e-8;      // the example's TOL
  const H2Summary s = SynthesizeH2(plant, options);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.message;
  const Eigen::MatrixXd ak = ReadResult("AK is", n, n), bk = ReadResult("BK is", n, nmeas);
  const Eigen::MatrixXd ck = ReadResult("CK is", ncon, n), dk = ReadResult("DK is", ncon, nmeas);
  EXPECT_NEAR(ak(0, 0), 88.0015, 1e-4);  // the data file was read as intended
  EXPECT_LT((s.controller.a - ak).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((s.controller.b - bk).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((s.controller.c - ck).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((s.controller.d - dk).cwiseAbs().maxCoeff(), 1e-4);
}

lti::StateSpace Tf(std::vector<double> num, std::vector<double> den) { return Realize(Rational{num, den}); }

void ExpectSameResponse(const lti::StateSpace& k, const lti::StateSpace& expected) {
  for (double w : {0.0, 0.01, 1.0, 10.0, 100.0, 1e3}) {
    const std::complex<double> s(0.0, w);
    const auto a = lti::Evaluate(k, s)(0, 0), b = lti::Evaluate(expected, s)(0, 0);
    EXPECT_NEAR(std::abs(a - b) / std::abs(b), 0.0, 1e-7) << "at w = " << w;
  }
}

MixedSensitivityWeights OracleWeights() {
  MixedSensitivityWeights w;
  w.w1 = Rational{{1.0}, {1.0, 0.01}};
  w.w3 = Rational{{0.01, 1.0}, {1.0}};
  return w;
}

TEST(H2Synthesis, MixedSensitivityOracleWithImproperW3) {
  const H2Summary s = MixedSensitivityH2(Tf({1.0}, {1.0, 1.0}), OracleWeights());
  ASSERT_TRUE(s.IsSolutionUsable()) << s.message;
  EXPECT_NEAR(s.closed_loop_h2_norm, 0.999901, 1e-6);
  EXPECT_EQ(s.controller.states(), 2);
  ExpectSameResponse(s.controller, Tf({98.99514888, 98.99514888}, {1.0, 100.9950994, 1.009850994}));
}

TEST(H2Synthesis, MixedSensitivityOracleWithW2) {
  MixedSensitivityWeights w = OracleWeights();
  w.w2 = Rational{{0.1}, {1.0}};
  const H2Summary s = MixedSensitivityH2(Tf({1.0}, {1.0, 1.0}), w);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.message;
  EXPECT_NEAR(s.closed_loop_h2_norm, 1.043271, 1e-6);
  ExpectSameResponse(s.controller, Tf({9.841474681, 9.841474681}, {1.0, 10.94997026, 0.1093997026}));
}

TEST(H2Synthesis, StabilizesAnUnstablePlant) {
  MixedSensitivityWeights w = OracleWeights();
  const H2Summary s = MixedSensitivityH2(Tf({1.0}, {1.0, -1.0}), w);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.message;
  EXPECT_TRUE(std::isfinite(s.closed_loop_h2_norm));
}

void ExpectTermination(const H2Summary& s, H2Termination t, const std::string& words) {
  EXPECT_EQ(s.termination, t) << ToString(s.termination) << ": " << s.message;
  EXPECT_FALSE(s.IsSolutionUsable());
  EXPECT_NE(s.message.find(words), std::string::npos) << s.message;
}

TEST(H2Synthesis, NamesEachFailedAssumption) {
  const lti::StateSpace g = Tf({1.0}, {1.0, 1.0});
  const GeneralizedPlant good = AugmentMixedSensitivity(g, OracleWeights());

  GeneralizedPlant d11 = good;
  d11.p.d(0, 0) = 1.0;
  ExpectTermination(SynthesizeH2(d11), H2Termination::kD11NotZero, "D11");

  GeneralizedPlant d21 = good;
  d21.p.d(d21.p.outputs() - 1, 0) = 0.0;
  ExpectTermination(SynthesizeH2(d21), H2Termination::kD21RankDeficient, "D21");

  MixedSensitivityWeights zero_w2;
  zero_w2.w1 = OracleWeights().w1;
  zero_w2.w2 = Rational{{0.0}, {1.0}};
  ExpectTermination(MixedSensitivityH2(g, zero_w2), H2Termination::kD12RankDeficient, "D12");

  MixedSensitivityWeights integrator = OracleWeights();
  integrator.w1 = Rational{{1.0}, {1.0, 0.0}};
  ExpectTermination(MixedSensitivityH2(g, integrator), H2Termination::kNotDetectable, "(C2, A) is not detectable");

  // An unstable mode that the control cannot reach.
  lti::StateSpace hidden{Eigen::MatrixXd(2, 2), Eigen::MatrixXd(2, 1), Eigen::MatrixXd(1, 2),
                         Eigen::MatrixXd::Zero(1, 1)};
  hidden.a << 1.0, 0.0, 0.0, -1.0;
  hidden.b << 0.0, 1.0;
  hidden.c << 1.0, 1.0;
  ExpectTermination(MixedSensitivityH2(hidden, OracleWeights()), H2Termination::kNotStabilizable,
                    "(A, B2) is not stabilizable");
}

TEST(H2Synthesis, RejectsWeightsOfTheWrongKind) {
  const lti::StateSpace g = Tf({1.0}, {1.0, 1.0});
  MixedSensitivityWeights w = OracleWeights();
  w.w1 = Rational{{1.0, 0.0}, {1.0, 1.0}};  // biproper W1: D11 ≠ 0
  EXPECT_THROW(AugmentMixedSensitivity(g, w), std::invalid_argument);
  w = OracleWeights();
  w.w3.reset();
  EXPECT_THROW(AugmentMixedSensitivity(g, w), std::invalid_argument);  // neither W2 nor W3
  w = OracleWeights();
  w.w3 = Rational{{1.0, 0.0, 0.0}, {1.0}};  // s²·G improper for relative degree 1
  EXPECT_THROW(AugmentMixedSensitivity(g, w), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::control

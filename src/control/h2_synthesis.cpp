#include "control/h2_synthesis.h"

#include <cmath>
#include <stdexcept>

#include "common/errors.h"
#include "lti/slicot.h"

namespace dampsel::control {
namespace {

using Eigen::MatrixXd;

H2Summary Fail(H2Termination t, std::string message) {
  H2Summary s;
  s.termination = t;
  s.message = std::move(message);
  return s;
}

int Rank(const MatrixXd& m, double rel_tol) {
  if (m.size() == 0) return 0;
  Eigen::JacobiSVD<MatrixXd> svd(m);
  const Eigen::VectorXd& sv = svd.singularValues();
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i) r += sv(i) > rel_tol * std::max(1.0, sv(0)) ? 1 : 0;
  return r;
}

}  // namespace

const char* ToString(H2Termination t) {
  switch (t) {
    case H2Termination::kSuccess:
      return "success";
    case H2Termination::kNotStabilizable:
      return "not_stabilizable";
    case H2Termination::kNotDetectable:
      return "not_detectable";
    case H2Termination::kD11NotZero:
      return "d11_not_zero";
    case H2Termination::kD12RankDeficient:
      return "d12_rank_deficient";
    case H2Termination::kD21RankDeficient:
      return "d21_rank_deficient";
    case H2Termination::kRiccatiFailed:
      return "riccati_failed";
    case H2Termination::kClosedLoopUnstable:
      return "closed_loop_unstable";
  }
  return "unknown";
}

void H2Options::Validate() const {
  if (!std::isfinite(rank_tolerance) || rank_tolerance >= 1.0) {
    throw std::invalid_argument("H2Options.rank_tolerance must be finite and < 1");
  }
}

H2Summary SynthesizeH2(const GeneralizedPlant& plant, const H2Options& options) {
  options.Validate();
  const lti::StateSpace& p = plant.p;
  p.CheckShape();
  const int ncon = plant.ncon, nmeas = plant.nmeas;
  const int m1 = p.inputs() - ncon, p1 = p.outputs() - nmeas;
  if (ncon < 1 || nmeas < 1 || m1 < 1 || p1 < 1) {
    throw std::invalid_argument(
        "SynthesizeH2: need at least one exogenous input, control, error output and measurement");
  }
  const double tol = options.rank_tolerance;
  const MatrixXd b2 = p.b.rightCols(ncon), c2 = p.c.bottomRows(nmeas);
  const MatrixXd d11 = p.d.topLeftCorner(p1, m1), d12 = p.d.topRightCorner(p1, ncon);
  const MatrixXd d21 = p.d.bottomLeftCorner(nmeas, m1);

  if (d11.size() > 0 && d11.cwiseAbs().maxCoeff() > tol * std::max(1.0, p.d.norm())) {
    return Fail(H2Termination::kD11NotZero,
                "D11 (the feedthrough from exogenous inputs to errors) must be zero; "
                "make W1 strictly proper");
  }
  if (Rank(d12, tol) < ncon) {
    return Fail(H2Termination::kD12RankDeficient,
                "D12 must have full column rank (" + std::to_string(ncon) +
                    "); penalize the control at high frequency (a biproper W3·G or a W2 with a feedthrough)");
  }
  if (Rank(d21, tol) < nmeas) {
    return Fail(H2Termination::kD21RankDeficient, "D21 must have full row rank (" + std::to_string(nmeas) + ")");
  }
  if (!lti::IsStabilizable(p.a, b2, tol)) {
    return Fail(H2Termination::kNotStabilizable,
                "(A, B2) is not stabilizable: a mode on or right of the imaginary axis cannot be moved by the control");
  }
  if (!lti::IsDetectable(c2, p.a, tol)) {
    return Fail(H2Termination::kNotDetectable,
                "(C2, A) is not detectable: a mode on or right of the imaginary axis (for example an integrator in W1) "
                "is not seen by the measurement");
  }

  const lti::slicot::Sb10hdOutput k = lti::slicot::Sb10hd(p.a, p.b, p.c, p.d, ncon, nmeas, tol);
  if (!k.status.ok()) {
    const H2Termination t = k.status.info == 1   ? H2Termination::kD12RankDeficient
                            : k.status.info == 2 ? H2Termination::kD21RankDeficient
                                                 : H2Termination::kRiccatiFailed;
    return Fail(t, k.status.message);
  }
  H2Summary s;
  s.controller = {k.ak, k.bk, k.ck, k.dk};
  s.full_order = s.controller.states();
  for (int i = 0; i < 4; ++i) s.rcond[i] = k.rcond(i);
  const lti::StateSpace closed = lti::LowerLft(p, s.controller, ncon, nmeas);
  if (!lti::IsStable(closed)) {
    return Fail(H2Termination::kClosedLoopUnstable, "the SB10HD controller does not stabilize the plant");
  }
  s.closed_loop_h2_norm = lti::H2Norm(closed);
  if (options.reduce_controller) s.controller = lti::MinimalRealization(s.controller);
  s.message = "H2-optimal controller of order " + std::to_string(s.controller.states()) + " (SB10HD order " +
              std::to_string(s.full_order) + ")";
  return s;
}

GeneralizedPlant AugmentMixedSensitivity(const lti::StateSpace& g, const MixedSensitivityWeights& weights) {
  g.CheckShape();
  if (g.inputs() != 1 || g.outputs() != 1) throw InternalError("mixed sensitivity: the plant G must be SISO");
  weights.w1.Validate("W1");
  if (!weights.w1.IsStrictlyProper()) {
    throw std::invalid_argument("W1 = " + weights.w1.ToString() +
                                " must be strictly proper (otherwise D11 ≠ 0 and the H2 norm of W1·S is infinite)");
  }
  if (weights.w2) {
    weights.w2->Validate("W2");
    if (!weights.w2->IsProper()) throw std::invalid_argument("W2 = " + weights.w2->ToString() + " must be proper");
  }
  if (!weights.w2 && !weights.w3) throw std::invalid_argument("mixed sensitivity: give W2, W3 or both");

  const lti::StateSpace w1 = Realize(weights.w1);
  const lti::StateSpace w2 = weights.w2 ? Realize(*weights.w2) : lti::StateSpace{};
  // W3·G shares G's states; its extra states are those of W3's proper part.
  const lti::StateSpace w3g = weights.w3 ? WeightTimesPlant(*weights.w3, g, "W3") : lti::StateSpace{};
  const int n = g.states(), n1 = w1.states(), n2 = weights.w2 ? w2.states() : 0;
  const int n3 = weights.w3 ? w3g.states() - n : 0;
  const int nz = 1 + (weights.w2 ? 1 : 0) + (weights.w3 ? 1 : 0);
  const int nx = n + n1 + n2 + n3;

  GeneralizedPlant gp;
  lti::StateSpace& p = gp.p;
  p.a = MatrixXd::Zero(nx, nx);
  p.b = MatrixXd::Zero(nx, 2);
  p.c = MatrixXd::Zero(nz + 1, nx);
  p.d = MatrixXd::Zero(nz + 1, 2);
  // G: ẋg = A xg + B u
  p.a.topLeftCorner(n, n) = g.a;
  p.b.block(0, 1, n, 1) = g.b;
  // W1 driven by e = w − G u = w − C xg − D u
  p.a.block(n, 0, n1, n) = -w1.b * g.c;
  p.a.block(n, n, n1, n1) = w1.a;
  p.b.block(n, 0, n1, 1) = w1.b;
  p.b.block(n, 1, n1, 1) = -w1.b * g.d;
  p.c.block(0, 0, 1, n) = -w1.d * g.c;
  p.c.block(0, n, 1, n1) = w1.c;
  p.d(0, 0) = w1.d(0, 0);
  p.d(0, 1) = -(w1.d * g.d)(0, 0);
  int row = 1;
  if (weights.w2) {  // W2 driven by u
    p.a.block(n + n1, n + n1, n2, n2) = w2.a;
    p.b.block(n + n1, 1, n2, 1) = w2.b;
    p.c.block(row, n + n1, 1, n2) = w2.c;
    p.d(row, 1) = w2.d(0, 0);
    ++row;
  }
  if (weights.w3) {  // W3·G driven by u; its first n states are G's
    const int o = n + n1 + n2;
    p.a.block(o, 0, n3, n) = w3g.a.block(n, 0, n3, n);
    p.a.block(o, o, n3, n3) = w3g.a.bottomRightCorner(n3, n3);
    p.b.block(o, 1, n3, 1) = w3g.b.bottomRows(n3);
    p.c.block(row, 0, 1, n) = w3g.c.leftCols(n);
    p.c.block(row, o, 1, n3) = w3g.c.rightCols(n3);
    p.d(row, 1) = w3g.d(0, 0);
    ++row;
  }
  // y = w − G u
  p.c.block(row, 0, 1, n) = -g.c;
  p.d(row, 0) = 1.0;
  p.d(row, 1) = -g.d(0, 0);
  return gp;
}

H2Summary MixedSensitivityH2(const lti::StateSpace& g, const MixedSensitivityWeights& weights,
                             const H2Options& options) {
  return SynthesizeH2(AugmentMixedSensitivity(g, weights), options);
}

std::string WeightText(const std::optional<Rational>& weight) {
  return weight ? weight->ToString() : std::string("none");
}

}  // namespace dampsel::control

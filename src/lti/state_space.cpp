#include "lti/state_space.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/errors.h"
#include "lti/slicot.h"

namespace dampsel::lti {
namespace {

using Eigen::MatrixXd;

std::string Dims(const MatrixXd& m) { return std::to_string(m.rows()) + "x" + std::to_string(m.cols()); }

// The PBH test: rank [A − λI, B] = n for every λ with Re λ ≥ 0.
bool PbhFullRank(const MatrixXd& a, const MatrixXd& b, double rel_tol) {
  const Eigen::Index n = a.rows();
  if (n == 0) return true;
  const Eigen::VectorXcd lambda = a.eigenvalues();
  const double scale = std::max({1.0, a.norm(), b.norm()});
  for (Eigen::Index i = 0; i < n; ++i) {
    if (lambda(i).real() < -rel_tol * scale) continue;
    Eigen::MatrixXcd m(n, n + b.cols());
    m.leftCols(n) = a.cast<std::complex<double>>() - lambda(i) * Eigen::MatrixXcd::Identity(n, n);
    m.rightCols(b.cols()) = b.cast<std::complex<double>>();
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues();
    if (sv(n - 1) <= rel_tol * scale) return false;
  }
  return true;
}

}  // namespace

void StateSpace::CheckShape() const {
  const auto n = a.rows();
  if (a.cols() != n || b.rows() != n || c.cols() != n || d.rows() != c.rows() || d.cols() != b.cols()) {
    throw InternalError("state space: inconsistent dimensions A " + Dims(a) + ", B " + Dims(b) + ", C " + Dims(c) +
                        ", D " + Dims(d));
  }
}

StateSpace StaticGain(double k) {
  return {MatrixXd(0, 0), MatrixXd(0, 1), MatrixXd(1, 0), MatrixXd::Constant(1, 1, k)};
}

StateSpace Subsystem(const StateSpace& g, const std::vector<int>& outputs, const std::vector<int>& inputs) {
  StateSpace s{g.a, MatrixXd(g.states(), static_cast<Eigen::Index>(inputs.size())),
               MatrixXd(static_cast<Eigen::Index>(outputs.size()), g.states()),
               MatrixXd(static_cast<Eigen::Index>(outputs.size()), static_cast<Eigen::Index>(inputs.size()))};
  for (std::size_t j = 0; j < inputs.size(); ++j) s.b.col(static_cast<Eigen::Index>(j)) = g.b.col(inputs[j]);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    s.c.row(static_cast<Eigen::Index>(i)) = g.c.row(outputs[i]);
    for (std::size_t j = 0; j < inputs.size(); ++j) {
      s.d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = g.d(outputs[i], inputs[j]);
    }
  }
  return s;
}

StateSpace Series(const StateSpace& first, const StateSpace& second) {
  if (first.outputs() != second.inputs()) {
    throw InternalError("Series: first has " + std::to_string(first.outputs()) + " outputs, second has " +
                        std::to_string(second.inputs()) + " inputs");
  }
  const int n1 = first.states(), n2 = second.states();
  StateSpace s;
  s.a = MatrixXd::Zero(n1 + n2, n1 + n2);
  s.a.topLeftCorner(n1, n1) = first.a;
  s.a.bottomLeftCorner(n2, n1) = second.b * first.c;
  s.a.bottomRightCorner(n2, n2) = second.a;
  s.b.resize(n1 + n2, first.inputs());
  s.b << first.b, second.b * first.d;
  s.c.resize(second.outputs(), n1 + n2);
  s.c << second.d * first.c, second.c;
  s.d = second.d * first.d;
  return s;
}

StateSpace Parallel(const StateSpace& g1, const StateSpace& g2) {
  if (g1.inputs() != g2.inputs() || g1.outputs() != g2.outputs()) {
    throw InternalError("Parallel: the systems have different input or output counts");
  }
  const int n1 = g1.states(), n2 = g2.states();
  StateSpace s;
  s.a = MatrixXd::Zero(n1 + n2, n1 + n2);
  s.a.topLeftCorner(n1, n1) = g1.a;
  s.a.bottomRightCorner(n2, n2) = g2.a;
  s.b.resize(n1 + n2, g1.inputs());
  s.b << g1.b, g2.b;
  s.c.resize(g1.outputs(), n1 + n2);
  s.c << g1.c, g2.c;
  s.d = g1.d + g2.d;
  return s;
}

StateSpace Scaled(const StateSpace& g, double k) { return {g.a, g.b, k * g.c, k * g.d}; }

StateSpace MinimalRealization(const StateSpace& g, double tol) {
  StateSpace m = g;
  slicot::Tb01pdMinimal(m.a, m.b, m.c, tol);
  return m;
}

Eigen::MatrixXcd Evaluate(const StateSpace& g, std::complex<double> s) {
  const int n = g.states();
  const Eigen::MatrixXcd si_a = s * Eigen::MatrixXcd::Identity(n, n) - g.a.cast<std::complex<double>>();
  return g.c.cast<std::complex<double>>() * si_a.partialPivLu().solve(g.b.cast<std::complex<double>>()) +
         g.d.cast<std::complex<double>>();
}

Eigen::VectorXcd Poles(const StateSpace& g) {
  if (g.states() == 0) return {};
  return g.a.eigenvalues();
}

bool IsStable(const StateSpace& g, double margin) {
  const Eigen::VectorXcd p = Poles(g);
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (p(i).real() >= -margin) return false;
  }
  return true;
}

bool IsStabilizable(const MatrixXd& a, const MatrixXd& b, double rel_tol) { return PbhFullRank(a, b, rel_tol); }

bool IsDetectable(const MatrixXd& c, const MatrixXd& a, double rel_tol) {
  return PbhFullRank(a.transpose(), c.transpose(), rel_tol);
}

ZeroPoleGain ToZeroPoleGain(const StateSpace& g) {
  if (g.inputs() != 1 || g.outputs() != 1) {
    throw InternalError("ToZeroPoleGain: the system is " + std::to_string(g.outputs()) + "x" +
                        std::to_string(g.inputs()) + ", not SISO");
  }
  const StateSpace m = MinimalRealization(g);
  const int n = m.states();
  ZeroPoleGain zpk;
  zpk.poles = Poles(m);
  // Transmission zeros: finite generalized eigenvalues of the system pencil
  // [A B; C D] − λ·[I 0; 0 0].
  MatrixXd pencil(n + 1, n + 1), e = MatrixXd::Zero(n + 1, n + 1);
  pencil << m.a, m.b, m.c, m.d;
  e.topLeftCorner(n, n).setIdentity();
  zpk.zeros = slicot::FiniteGeneralizedEigenvalues(pencil, e);
  // k from one evaluation away from every pole and zero.
  double radius = 1.0;
  for (Eigen::Index i = 0; i < zpk.poles.size(); ++i) radius = std::max(radius, std::abs(zpk.poles(i)));
  for (Eigen::Index i = 0; i < zpk.zeros.size(); ++i) radius = std::max(radius, std::abs(zpk.zeros(i)));
  const std::complex<double> s0(0.3 * radius, 1.7 * radius);
  std::complex<double> ratio = Evaluate(m, s0)(0, 0);
  for (Eigen::Index i = 0; i < zpk.poles.size(); ++i) ratio *= (s0 - zpk.poles(i));
  for (Eigen::Index i = 0; i < zpk.zeros.size(); ++i) ratio /= (s0 - zpk.zeros(i));
  zpk.gain = ratio.real();
  return zpk;
}

MatrixXd DcGain(const StateSpace& g) {
  if (g.states() == 0) return g.d;
  Eigen::FullPivLU<MatrixXd> lu(g.a);
  if (!lu.isInvertible()) throw std::domain_error("DcGain: A is singular (a pole at s = 0)");
  return g.d - g.c * lu.solve(g.b);
}

double H2Norm(const StateSpace& g) {
  if (g.d.size() > 0 && g.d.cwiseAbs().maxCoeff() > 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  if (g.states() == 0) return 0.0;
  if (!IsStable(g)) return std::numeric_limits<double>::infinity();
  const slicot::LyapunovOutput gram = slicot::Sb03mdControllabilityGramian(g.a, g.b * g.b.transpose());
  if (!gram.status.ok()) return std::numeric_limits<double>::infinity();
  return std::sqrt(std::max(0.0, (g.c * gram.x * g.c.transpose()).trace()));
}

StateSpace LowerLft(const StateSpace& p, const StateSpace& k, int ncon, int nmeas) {
  const int n = p.states(), nk = k.states();
  const int m1 = p.inputs() - ncon, p1 = p.outputs() - nmeas;
  if (k.inputs() != nmeas || k.outputs() != ncon) {
    throw InternalError("LowerLft: the controller is " + std::to_string(k.outputs()) + "x" +
                        std::to_string(k.inputs()) + ", expected " + std::to_string(ncon) + "x" +
                        std::to_string(nmeas));
  }
  const MatrixXd b1 = p.b.leftCols(m1), b2 = p.b.rightCols(ncon);
  const MatrixXd c1 = p.c.topRows(p1), c2 = p.c.bottomRows(nmeas);
  const MatrixXd d11 = p.d.topLeftCorner(p1, m1), d12 = p.d.topRightCorner(p1, ncon);
  const MatrixXd d21 = p.d.bottomLeftCorner(nmeas, m1), d22 = p.d.bottomRightCorner(nmeas, ncon);
  // y = C2 x + D21 w + D22 u, u = Ck xk + Dk y  ⇒  u = R⁻¹ (Ck xk + Dk C2 x + Dk D21 w)
  const MatrixXd r = MatrixXd::Identity(ncon, ncon) - k.d * d22;
  Eigen::FullPivLU<MatrixXd> lu(r);
  if (!lu.isInvertible()) throw std::domain_error("LowerLft: I - DK*D22 is singular; the loop is ill-posed");
  const MatrixXd rinv = lu.inverse();
  // u = Fx x + Fk xk + Fw w ; y = C2 x + D21 w + D22 u
  const MatrixXd fx = rinv * k.d * c2, fk = rinv * k.c, fw = rinv * k.d * d21;
  const MatrixXd yx = c2 + d22 * fx, yk = d22 * fk, yw = d21 + d22 * fw;
  StateSpace cl;
  cl.a.resize(n + nk, n + nk);
  cl.a << p.a + b2 * fx, b2 * fk, k.b * yx, k.a + k.b * yk;
  cl.b.resize(n + nk, m1);
  cl.b << b1 + b2 * fw, k.b * yw;
  cl.c.resize(p1, n + nk);
  cl.c << c1 + d12 * fx, d12 * fk;
  cl.d = d11 + d12 * fw;
  return cl;
}

}  // namespace dampsel::lti

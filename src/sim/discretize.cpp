#include "sim/discretize.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "common/errors.h"
#include "common/text.h"

namespace dampsel::sim {

DiscreteLti DiscretizeFirstOrderHold(const lti::StateSpace& g, double step_s) {
  if (!std::isfinite(step_s) || step_s <= 0.0) {
    throw std::invalid_argument("time step dt must be finite and > 0, got " + ToText(step_s) + " s");
  }
  g.CheckShape();
  const int n = g.states(), m = g.inputs();
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  big.topLeftCorner(n, n) = g.a * step_s;
  big.block(0, n, n, m) = g.b * step_s;
  big.block(n, n + m, m, m).setIdentity();
  const Eigen::MatrixXd e = big.exp();
  DiscreteLti d;
  d.phi = e.topLeftCorner(n, n);
  d.gamma1 = e.block(0, n + m, n, m);
  d.gamma0 = e.block(0, n, n, m) - d.gamma1;
  d.c = g.c;
  d.d = g.d;
  d.step_s = step_s;
  return d;
}

namespace {

// x[k+1] = Φ·x[k] + Γ0·u[k] + Γ1·u[k+1] with N known at compile time. The
// state is padded with zeros up to N so that Eigen can use whole SIMD packets.
template <int N>
void RunFixed(const DiscreteLti& sys, const std::vector<double>& u, Eigen::MatrixXd& y) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  const int n = sys.states();
  const auto p = static_cast<int>(sys.c.rows());
  Mat phi = Mat::Zero();
  phi.topLeftCorner(n, n) = sys.phi;
  Vec g0 = Vec::Zero(), g1 = Vec::Zero();
  g0.head(n) = sys.gamma0.col(0);
  g1.head(n) = sys.gamma1.col(0);
  Eigen::Matrix<double, Eigen::Dynamic, N> c = Eigen::Matrix<double, Eigen::Dynamic, N>::Zero(p, N);
  c.leftCols(n) = sys.c;
  const Eigen::VectorXd d = sys.d.col(0);
  Vec x = Vec::Zero();
  const std::size_t samples = u.size();
  for (std::size_t k = 0; k < samples; ++k) {
    const double uk = u[k];
    // lazyProduct keeps Eigen on its unrolled coefficient path for N = 8
    // instead of the general matrix-vector kernel (17 → 50 M steps/s for the
    // 7-state emulation loop, see benchmarks/README.md).
    y.col(static_cast<Eigen::Index>(k)).noalias() = c.lazyProduct(x) + d * uk;
    // lazyProduct does not guard against aliasing: evaluate into a temporary.
    if (k + 1 < samples) {
      const Vec next = phi.lazyProduct(x) + g0 * uk + g1 * u[k + 1];
      x = next;
    }
  }
}

void RunDynamic(const DiscreteLti& sys, const std::vector<double>& u, Eigen::MatrixXd& y) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.states()), next(sys.states());
  const Eigen::VectorXd g0 = sys.gamma0.col(0), g1 = sys.gamma1.col(0), d = sys.d.col(0);
  for (std::size_t k = 0; k < u.size(); ++k) {
    y.col(static_cast<Eigen::Index>(k)).noalias() = sys.c * x;
    y.col(static_cast<Eigen::Index>(k)) += d * u[k];
    if (k + 1 < u.size()) {
      next.noalias() = sys.phi * x;
      next += g0 * u[k] + g1 * u[k + 1];
      x.swap(next);
    }
  }
}

}  // namespace

Eigen::MatrixXd SimulateSingleInput(const DiscreteLti& sys, const std::vector<double>& u) {
  if (sys.gamma0.cols() != 1) throw InternalError("SimulateSingleInput: the system has more than one input");
  Eigen::MatrixXd y(sys.c.rows(), static_cast<Eigen::Index>(u.size()));
  const int n = sys.states();
  if (n <= 2) {
    RunFixed<2>(sys, u, y);
  } else if (n <= 4) {
    RunFixed<4>(sys, u, y);
  } else if (n <= 6) {
    RunFixed<6>(sys, u, y);
  } else if (n <= 8) {
    RunFixed<8>(sys, u, y);
  } else {
    RunDynamic(sys, u, y);
  }
  return y;
}

}  // namespace dampsel::sim

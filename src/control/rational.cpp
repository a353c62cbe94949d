#include "control/rational.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dampsel::control {
namespace {

using Eigen::MatrixXd;

std::vector<double> Trimmed(const std::vector<double>& p) {
  std::size_t first = 0;
  while (first + 1 < p.size() && p[first] == 0.0) ++first;
  return {p.begin() + static_cast<std::ptrdiff_t>(first), p.end()};
}

// num = q·den + r with deg r < deg den (descending coefficients).
void Divide(const std::vector<double>& num, const std::vector<double>& den, std::vector<double>* q,
            std::vector<double>* r) {
  std::vector<double> rem = num;
  const std::size_t nd = den.size();
  if (rem.size() < nd) {
    q->assign(1, 0.0);
    *r = rem;
    return;
  }
  q->assign(rem.size() - nd + 1, 0.0);
  for (std::size_t i = 0; i < q->size(); ++i) {
    const double c = rem[i] / den[0];
    (*q)[i] = c;
    for (std::size_t j = 0; j < nd; ++j) rem[i + j] -= c * den[j];
  }
  r->assign(rem.end() - static_cast<std::ptrdiff_t>(nd - 1), rem.end());
}

}  // namespace

int Rational::NumeratorDegree() const { return static_cast<int>(Trimmed(num).size()) - 1; }
int Rational::DenominatorDegree() const { return static_cast<int>(Trimmed(den).size()) - 1; }

void Rational::Validate(const std::string& what) const {
  if (num.empty() || den.empty()) throw std::invalid_argument(what + ": numerator and denominator must not be empty");
  for (double c : num)
    if (!std::isfinite(c)) throw std::invalid_argument(what + ": numerator coefficients must be finite");
  for (double c : den)
    if (!std::isfinite(c)) throw std::invalid_argument(what + ": denominator coefficients must be finite");
  bool nonzero = false;
  for (double c : den) nonzero = nonzero || c != 0.0;
  if (!nonzero) throw std::invalid_argument(what + ": the denominator is zero");
}

std::string Rational::ToString() const {
  auto poly = [](const std::vector<double>& p) {
    std::ostringstream os;
    const std::vector<double> t = Trimmed(p);
    const int deg = static_cast<int>(t.size()) - 1;
    bool first = true;
    for (int i = 0; i <= deg; ++i) {
      const double c = t[static_cast<std::size_t>(i)];
      if (c == 0.0 && deg > 0) continue;
      const int k = deg - i;
      os << (first ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + ")) << std::abs(c);
      if (k >= 1) os << "s";
      if (k >= 2) os << "^" << k;
      first = false;
    }
    return os.str();
  };
  std::ostringstream os;
  os << '(' << poly(num) << ")/(" << poly(den) << ')';
  return os.str();
}

lti::StateSpace Realize(const Rational& w) {
  w.Validate("weight");
  if (!w.IsProper()) throw std::invalid_argument("Realize: " + w.ToString() + " is improper");
  const std::vector<double> den = Trimmed(w.den);
  std::vector<double> q, r;
  Divide(Trimmed(w.num), den, &q, &r);
  const int n = static_cast<int>(den.size()) - 1;
  lti::StateSpace s{MatrixXd::Zero(n, n), MatrixXd::Zero(n, 1), MatrixXd::Zero(1, n),
                    MatrixXd::Constant(1, 1, q.back())};
  // Controllable canonical form of r(s)/den(s), den monic after scaling.
  for (int i = 0; i < n; ++i) {
    s.a(0, i) = -den[static_cast<std::size_t>(i) + 1] / den[0];
    if (i + 1 < n) s.a(i + 1, i) = 1.0;
    // r has n coefficients (descending); state i multiplies s^(n-1-i).
    const std::size_t ri = static_cast<std::size_t>(i) + r.size() - static_cast<std::size_t>(n);
    s.c(0, i) = (ri < r.size() ? r[ri] : 0.0) / den[0];
  }
  if (n > 0) s.b(0, 0) = 1.0;
  return s;
}

lti::StateSpace WeightTimesPlant(const Rational& w, const lti::StateSpace& g, const std::string& what) {
  w.Validate(what);
  if (g.inputs() != 1 || g.outputs() != 1) throw std::invalid_argument(what + ": the plant must be SISO");
  const std::vector<double> den = Trimmed(w.den);
  std::vector<double> q, r;
  Divide(Trimmed(w.num), den, &q, &r);
  // Proper part: (r/den + q0) = Wp, realized in series after G.
  Rational proper{r.empty() ? std::vector<double>{0.0} : r, den};
  lti::StateSpace wp = Realize(proper);
  wp.d(0, 0) += q.back();
  lti::StateSpace wg = lti::Series(g, wp);
  // Polynomial part Σ_{k≥1} q_k·s^k acting on G, sharing G's states.
  // s^k·G = C·A^k·(sI−A)⁻¹·B + Σ_{j<k} C·A^j·B·s^(k−1−j) + D·s^k, which is
  // proper iff D = 0 and C·A^j·B = 0 for j ≤ k−2 (q is trimmed, so the
  // highest power, order, carries a non-zero coefficient).
  const int order = static_cast<int>(q.size()) - 1;
  auto improper = [&](const std::string& why) {
    return std::invalid_argument(what + " = " + w.ToString() + " is improper and " + why + ", so " + what +
                                 " times the plant is improper");
  };
  const double scale = std::max(1.0, g.a.norm());
  if (order >= 1 && std::abs(g.d(0, 0)) > 0.0) throw improper("the plant has a feedthrough");
  MatrixXd cak = g.c;  // C·A^(k−1) at step k
  for (int k = 1; k <= order; ++k) {
    const double markov = (cak * g.b)(0, 0);  // C·A^(k−1)·B
    if (k < order) {
      const double tol = 1e-10 * g.c.norm() * std::pow(scale, k - 1) * g.b.norm();
      if (std::abs(markov) > tol) {
        throw improper("the plant's relative degree is " + std::to_string(k) + " (the weight needs at least " +
                       std::to_string(order) + ")");
      }
    }
    cak = (cak * g.a).eval();  // C·A^k
    const double qk = q[static_cast<std::size_t>(order - k)];
    wg.c.leftCols(g.states()) += qk * cak;
    wg.d(0, 0) += qk * markov;
  }
  return wg;
}

}  // namespace dampsel::control

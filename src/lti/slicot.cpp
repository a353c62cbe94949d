#include "lti/slicot.h"

#include <lapacke.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

extern "C" {
// Fortran calling convention; LOGICAL is a Fortran INTEGER of default kind.
void sb10hd_(const int* n, const int* m, const int* np, const int* ncon, const int* nmeas, const double* a,
             const int* lda, const double* b, const int* ldb, const double* c, const int* ldc, const double* d,
             const int* ldd, double* ak, const int* ldak, double* bk, const int* ldbk, double* ck, const int* ldck,
             double* dk, const int* lddk, double* rcond, const double* tol, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info);
void tb01pd_(const char* job, const char* equil, const int* n, const int* m, const int* p, double* a, const int* lda,
             double* b, const int* ldb, double* c, const int* ldc, int* nr, const double* tol, int* iwork,
             double* dwork, const int* ldwork, int* info, std::size_t job_len, std::size_t equil_len);
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana, const int* n, double* a,
             const int* lda, double* u, const int* ldu, double* c, const int* ldc, double* scale, double* sep,
             double* ferr, double* wr, double* wi, int* iwork, double* dwork, const int* ldwork, int* info, std::size_t,
             std::size_t, std::size_t, std::size_t);
}

namespace dampsel::lti::slicot {
namespace {

int Ld(Eigen::Index rows) { return std::max<int>(1, static_cast<int>(rows)); }

std::string Sb10hdMessage(int info) {
  switch (info) {
    case 1:
      return "SB10HD: D12 does not have full column rank";
    case 2:
      return "SB10HD: D21 does not have full row rank";
    case 3:
      return "SB10HD: the SVD of D12 or D21 did not converge";
    case 4:
      return "SB10HD: the X-Riccati equation was not solved successfully";
    case 5:
      return "SB10HD: the Y-Riccati equation was not solved successfully";
    default:
      return "SB10HD: argument " + std::to_string(-info) + " had an illegal value";
  }
}

}  // namespace

Sb10hdOutput Sb10hd(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                    const Eigen::MatrixXd& d, int ncon, int nmeas, double tol) {
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(b.cols());
  const int np = static_cast<int>(c.rows());
  const int m1 = m - ncon, np1 = np - nmeas;
  const int q = std::max({m1, ncon, np1, nmeas});
  // The documented upper bound on the workspace that performs well.
  const int ldwork =
      2 * q * (3 * q + 2 * n) + std::max({1, q * (q + std::max(n, 5) + 1), n * (14 * n + 12 + 2 * q) + 5});
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> iwork(static_cast<std::size_t>(std::max({1, 2 * n, n * n})));
  std::vector<int> bwork(static_cast<std::size_t>(std::max(1, 2 * n)));

  Sb10hdOutput out;
  out.ak.setZero(n, n);
  out.bk.setZero(n, nmeas);
  out.ck.setZero(ncon, n);
  out.dk.setZero(ncon, nmeas);
  const int lda = Ld(n), ldb = Ld(n), ldc = Ld(np), ldd = Ld(np);
  const int ldak = Ld(n), ldbk = Ld(n), ldck = Ld(ncon), lddk = Ld(ncon);
  int info = 0;
  sb10hd_(&n, &m, &np, &ncon, &nmeas, a.data(), &lda, b.data(), &ldb, c.data(), &ldc, d.data(), &ldd, out.ak.data(),
          &ldak, out.bk.data(), &ldbk, out.ck.data(), &ldck, out.dk.data(), &lddk, out.rcond.data(), &tol, iwork.data(),
          dwork.data(), &ldwork, bwork.data(), &info);
  out.status.info = info;
  if (info != 0) out.status.message = Sb10hdMessage(info);
  return out;
}

int Tb01pdMinimal(Eigen::MatrixXd& a, Eigen::MatrixXd& b, Eigen::MatrixXd& c, double tol) {
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(b.cols());
  const int p = static_cast<int>(c.rows());
  if (n == 0) return 0;
  const int maxmp = std::max(m, p);
  // TB01PD uses B as N×max(M,P) and C as max(M,P)×N workspace.
  Eigen::MatrixXd bw = Eigen::MatrixXd::Zero(n, maxmp);
  bw.leftCols(m) = b;
  Eigen::MatrixXd cw = Eigen::MatrixXd::Zero(maxmp, n);
  cw.topRows(p) = c;
  const int lda = Ld(n), ldb = Ld(n), ldc = Ld(maxmp);
  const int ldwork = std::max(1, n + std::max(n, 3 * maxmp)) * 4;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> iwork(static_cast<std::size_t>(n + maxmp));
  int nr = 0, info = 0;
  tb01pd_("M", "S", &n, &m, &p, a.data(), &lda, bw.data(), &ldb, cw.data(), &ldc, &nr, &tol, iwork.data(), dwork.data(),
          &ldwork, &info, 1, 1);
  if (info != 0) {
    throw std::logic_error("TB01PD: argument " + std::to_string(-info) + " had an illegal value");
  }
  a = a.topLeftCorner(nr, nr).eval();
  b = bw.topLeftCorner(nr, m).eval();
  c = cw.topLeftCorner(p, nr).eval();
  return nr;
}

LyapunovOutput Sb03mdControllabilityGramian(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q) {
  const int n = static_cast<int>(a.rows());
  LyapunovOutput out;
  if (n == 0) {
    out.x.resize(0, 0);
    return out;
  }
  Eigen::MatrixXd aw = a;
  Eigen::MatrixXd u(n, n);
  out.x = -q;  // SB03MD solves op(A)ᵀX + X·op(A) = scale·C; with TRANA='T', A·X + X·Aᵀ.
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  std::vector<int> iwork(static_cast<std::size_t>(n * n));
  const int ldwork = std::max(1, 2 * n * n + 8 * n);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  const int ld = Ld(n);
  double scale = 1.0, sep = 0.0, ferr = 0.0;
  int info = 0;
  sb03md_("C", "X", "N", "T", &n, aw.data(), &ld, u.data(), &ld, out.x.data(), &ld, &scale, &sep, &ferr, wr.data(),
          wi.data(), iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  out.status.info = info;
  if (info != 0) {
    out.status.message = info == n + 1 ? "SB03MD: A and -A have common or close eigenvalues (A is not stable)"
                                       : "SB03MD: the QR algorithm failed to compute the eigenvalues of A";
    return out;
  }
  if (scale != 1.0) out.x /= scale;
  return out;
}

Eigen::VectorXcd FiniteGeneralizedEigenvalues(const Eigen::MatrixXd& a, const Eigen::MatrixXd& e) {
  const lapack_int n = static_cast<lapack_int>(a.rows());
  if (n == 0) return {};
  Eigen::MatrixXd aw = a, ew = e;
  Eigen::VectorXd alphar(n), alphai(n), beta(n);
  const lapack_int info = LAPACKE_dggev(LAPACK_COL_MAJOR, 'N', 'N', n, aw.data(), n, ew.data(), n, alphar.data(),
                                        alphai.data(), beta.data(), nullptr, 1, nullptr, 1);
  if (info != 0) {
    throw std::runtime_error("LAPACK dggev failed with INFO = " + std::to_string(info));
  }
  // An eigenvalue is infinite when beta vanishes; numerically it shows up as
  // a magnitude far beyond the scale of the pencil.
  const double limit = 1e8 * std::max(1.0, a.cwiseAbs().colwise().sum().maxCoeff());
  std::vector<std::complex<double>> finite;
  for (lapack_int i = 0; i < n; ++i) {
    const double mag = std::hypot(alphar(i), alphai(i));
    if (mag < limit * std::abs(beta(i))) {
      finite.emplace_back(alphar(i) / beta(i), alphai(i) / beta(i));
    }
  }
  Eigen::VectorXcd out(static_cast<Eigen::Index>(finite.size()));
  for (std::size_t i = 0; i < finite.size(); ++i) out(static_cast<Eigen::Index>(i)) = finite[i];
  return out;
}

}  // namespace dampsel::lti::slicot

// The only place that calls SLICOT and LAPACK. Each routine is wrapped once:
// matrices go in and out as Eigen column-major matrices (the Fortran layout),
// and a non-zero INFO becomes a named, reported outcome.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>

namespace dampsel::lti::slicot {

/// Result of a wrapped call: info is the routine's INFO, message names the
/// routine and explains a non-zero INFO.
struct CallStatus {
  int info = 0;
  std::string message;
  bool ok() const { return info == 0; }
};

/// SB10HD: H2-optimal controller for P = [A B1 B2; C1 0 D12; C2 D21 D22].
/// The caller has already checked the assumptions (SB10HD does not check D11).
struct Sb10hdOutput {
  Eigen::MatrixXd ak, bk, ck, dk;
  Eigen::Vector4d rcond = Eigen::Vector4d::Zero();
  CallStatus status;
};
Sb10hdOutput Sb10hd(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                    const Eigen::MatrixXd& d, int ncon, int nmeas, double tol);

/// TB01PD (JOB = 'M', EQUIL = 'S'): minimal realization (A, B, C) in place.
/// Returns the reduced order; the matrices are resized to it.
int Tb01pdMinimal(Eigen::MatrixXd& a, Eigen::MatrixXd& b, Eigen::MatrixXd& c, double tol);

/// SB03MD (continuous, JOB = 'X'): solves A·X + X·Aᵀ = -Q for X (A stable).
/// On failure status.info != 0 and X is undefined.
struct LyapunovOutput {
  Eigen::MatrixXd x;
  CallStatus status;
};
LyapunovOutput Sb03mdControllabilityGramian(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q);

/// LAPACK dggev: finite generalized eigenvalues of the pencil (A, E).
Eigen::VectorXcd FiniteGeneralizedEigenvalues(const Eigen::MatrixXd& a, const Eigen::MatrixXd& e);

}  // namespace dampsel::lti::slicot

// Continuous-time LTI systems in state-space form and the operations the
// impedance design needs: interconnection, frequency response, poles, zeros,
// minimal realization, structural checks and the H2 norm.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace dampsel::lti {

/// ẋ = A·x + B·u, y = C·x + D·u. Dimensions: A n×n, B n×m, C p×n, D p×m.
struct StateSpace {
  Eigen::MatrixXd a, b, c, d;

  int states() const { return static_cast<int>(a.rows()); }
  int inputs() const { return static_cast<int>(d.cols()); }
  int outputs() const { return static_cast<int>(d.rows()); }
  /// Throws std::invalid_argument when the four matrices do not fit together.
  void CheckShape() const;
};

/// A static gain k (no states, one input, one output).
StateSpace StaticGain(double k);

/// The sub-system from the chosen inputs to the chosen outputs.
StateSpace Subsystem(const StateSpace& g, const std::vector<int>& outputs, const std::vector<int>& inputs);

/// second ∘ first: u → first → second → y. first.outputs() == second.inputs().
StateSpace Series(const StateSpace& first, const StateSpace& second);

/// g1 + g2 (same input and output counts).
StateSpace Parallel(const StateSpace& g1, const StateSpace& g2);

/// k·g.
StateSpace Scaled(const StateSpace& g, double k);

/// Minimal realization by orthogonal staircase reduction (SLICOT TB01PD).
/// tol is TB01PD's relative rank tolerance; the default 1e-10 removes modes
/// that cancel exactly in exact arithmetic (SLICOT's own default, n²·eps, is
/// too tight for cancellations carried through a few products).
StateSpace MinimalRealization(const StateSpace& g, double tol = 1e-10);

/// G(s) = C·(sI − A)⁻¹·B + D, p×m.
Eigen::MatrixXcd Evaluate(const StateSpace& g, std::complex<double> s);

/// Eigenvalues of A.
Eigen::VectorXcd Poles(const StateSpace& g);

/// True when every eigenvalue of A has real part < -margin.
bool IsStable(const StateSpace& g, double margin = 0.0);

/// (A, B) stabilizable / (C, A) detectable by the PBH rank test on the
/// eigenvalues with non-negative real part. rel_tol scales the rank test.
bool IsStabilizable(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double rel_tol = 1e-9);
bool IsDetectable(const Eigen::MatrixXd& c, const Eigen::MatrixXd& a, double rel_tol = 1e-9);

/// Zeros, poles and gain of a SISO system: G(s) = k·Π(s − zᵢ)/Π(s − pᵢ).
/// The realization is made minimal first, so the zeros are transmission zeros.
struct ZeroPoleGain {
  Eigen::VectorXcd zeros;
  Eigen::VectorXcd poles;
  double gain = 0.0;
};
/// Throws std::invalid_argument unless g is SISO.
ZeroPoleGain ToZeroPoleGain(const StateSpace& g);

/// G(0) = D − C·A⁻¹·B. Throws std::domain_error when A is singular.
Eigen::MatrixXd DcGain(const StateSpace& g);

/// H2 norm sqrt(trace(C·P·Cᵀ)), P the controllability Gramian (SLICOT SB03MD).
/// +inf when g is unstable or D ≠ 0 (the norm does not exist).
double H2Norm(const StateSpace& g);

/// Lower linear fractional transformation: P with the last nmeas outputs and
/// ncon inputs closed by u = K·y. Throws std::domain_error if I − D22·DK is
/// singular (the loop is ill-posed).
StateSpace LowerLft(const StateSpace& p, const StateSpace& k, int ncon, int nmeas);

}  // namespace dampsel::lti

// The paper's quarter car with an actuator between the masses, eqs. (1)–(21).
//
// Sign convention (used everywhere in dampsel, written down here once):
//   z_s, z_us, z_r  displacements of body, wheel and road from static
//                   equilibrium, positive up;
//   rel = z_s − z_us, the suspension deflection; rel increasing is extension,
//                   rel decreasing is compression;
//   suspension force f = f_r + F_c acts in tension: positive f pulls the
//                   masses together (eq. 1: Ms·z̈s = −F_c − f_r), so a damper
//                   force carries the sign of the deflection velocity.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "lti/state_space.h"

namespace dampsel::model {

/// Quarter-car parameters; the defaults are the paper's (after Fateh 2009).
struct QuarterCar {
  double sprung_mass_kg = 243.0;              // Ms
  double unsprung_mass_kg = 40.0;             // Mus
  double suspension_damping_Nspm = 370.0;     // Bs
  double tyre_damping_Nspm = 414.0;           // Bus
  double suspension_stiffness_Npm = 14671.0;  // Ks
  double tyre_stiffness_Npm = 124660.0;       // Kus

  /// Throws std::invalid_argument naming the field and the rule: masses and
  /// stiffnesses finite and > 0, dampings finite and >= 0.
  void Validate() const;
};

/// One row per parameter, for flags, files and reports: name with unit,
/// pointer-to-member, and whether zero is allowed.
struct QuarterCarField {
  const char* name;
  double QuarterCar::*member;
  bool zero_allowed;
  const char* description;
};
const QuarterCarField* QuarterCarFieldsBegin();
const QuarterCarField* QuarterCarFieldsEnd();

/// Indices into the outputs of PlantModel().
enum PlantOutput : int {
  kRel = 0,             // z_s − z_us [m]
  kPassiveForce = 1,    // f_r = Ks·rel + Bs·rel̇ [N], eq. (15)
  kSprungAccel = 2,     // z̈_s [m/s²]
  kRelVelocity = 3,     // rel̇ [m/s]
  kTyreDeflection = 4,  // z_us − z_r [m]
  kPlantOutputCount = 5,
};
/// Indices into the inputs of PlantModel(), eq. (10).
enum PlantInput : int { kRoad = 0, kActuator = 1 };

/// M, B, K, L, N of eqs. (4)–(8).
struct SecondOrderForm {
  Eigen::Matrix2d m, b, k, l, n;
};
SecondOrderForm MatricesOf(const QuarterCar& car);

/// A state-space realization of eq. (3), M·ẍ + B·ẋ + K·x = L·u + N·u̇, with
/// inputs u = [z_r, F_c] and the outputs of PlantOutput.
///
/// The input-derivative term N·u̇ (tyre damping acting on ż_r) is handled
/// exactly with the state ξ = [x; M·ẋ − N·u]: then
///   ẋ = M⁻¹·ξ₂ + M⁻¹·N·u,   ξ̇₂ = −K·x − B·ẋ + L·u,
/// which needs no derivative of the road.
lti::StateSpace PlantModel(const QuarterCar& car);

/// H(s) of eq. (20): [[R1, P1], [R2, P2]] (rows rel, f_r; columns z_r, F_c),
/// evaluated directly from M, B, K, L, N.
Eigen::Matrix2cd TransferMatrix(const QuarterCar& car, std::complex<double> s);

/// Undamped natural frequencies of the two-mass system (rad/s), ascending.
Eigen::Vector2d UndampedNaturalFrequencies(const QuarterCar& car);

/// A mode of the damped two-mass system: its natural frequency |λ|/2π and
/// damping ratio −Re λ/|λ| from the eigenvalues λ of eq. (3) without input.
/// An overdamped mode (two real eigenvalues) reports the slower one's rate as
/// its frequency and ζ = 1.
struct Mode {
  double frequency_hz = 0.0, damping_ratio = 0.0;
};
struct Modes {
  Mode body, wheel_hop;  // the slower and the faster mode
};
Modes NaturalModes(const QuarterCar& car);

/// What puts a car outside the corners of road and race vehicles, one
/// sentence each naming the figure, the range and the parameters it rests
/// on (empty when none does). The ranges are wide of passenger cars (body
/// about 1–2 Hz, wheel hop about 10–15 Hz) and race cars (body up to about
/// 5 Hz): undamped body mode 0.3–8 Hz, wheel hop 3–50 Hz, and the damping
/// ratios Bs/(2√(Ks·Ms)) and Bus/(2√(Kus·Mus)) at most 3. Outside them a
/// value is most likely in another unit (grams, N/mm, kN·s/m); the figures
/// computed on it are still the model's, so this is a caveat, not a refusal.
std::vector<std::string> OutsideVehicleRanges(const QuarterCar& car);

/// Static deflections under gravity (m): spring and tyre compressions.
struct StaticDeflection {
  double suspension_m;
  double tyre_m;
};
StaticDeflection StaticDeflectionUnderGravity(const QuarterCar& car, double gravity_mps2 = 9.80665);

}  // namespace dampsel::model

#include "model/quarter_car.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/text.h"

namespace dampsel::model {
namespace {

using Eigen::MatrixXd;

constexpr QuarterCarField kFields[] = {
    {"sprung_mass_kg", &QuarterCar::sprung_mass_kg, false, "sprung (body) mass Ms"},
    {"unsprung_mass_kg", &QuarterCar::unsprung_mass_kg, false, "unsprung (wheel) mass Mus"},
    {"suspension_damping_Nspm", &QuarterCar::suspension_damping_Nspm, true, "installed suspension damping Bs"},
    {"tyre_damping_Nspm", &QuarterCar::tyre_damping_Nspm, true, "tyre damping Bus"},
    {"suspension_stiffness_Npm", &QuarterCar::suspension_stiffness_Npm, false, "suspension spring rate Ks"},
    {"tyre_stiffness_Npm", &QuarterCar::tyre_stiffness_Npm, false, "tyre vertical stiffness Kus"},
};

}  // namespace

const QuarterCarField* QuarterCarFieldsBegin() { return std::begin(kFields); }
const QuarterCarField* QuarterCarFieldsEnd() { return std::end(kFields); }

void QuarterCar::Validate() const {
  for (const QuarterCarField& f : kFields) {
    const double v = this->*f.member;
    if (!std::isfinite(v)) throw std::invalid_argument(std::string(f.name) + " must be finite, got " + ToText(v));
    if (f.zero_allowed ? v < 0.0 : v <= 0.0) {
      throw std::invalid_argument(std::string(f.name) + (f.zero_allowed ? " must be >= 0" : " must be > 0") + ", got " +
                                  ToText(v));
    }
  }
}

SecondOrderForm MatricesOf(const QuarterCar& car) {
  const double ms = car.sprung_mass_kg, mus = car.unsprung_mass_kg;
  const double bs = car.suspension_damping_Nspm, bus = car.tyre_damping_Nspm;
  const double ks = car.suspension_stiffness_Npm, kus = car.tyre_stiffness_Npm;
  SecondOrderForm f;
  f.m << ms, 0, 0, mus;           // eq. (4)
  f.b << bs, -bs, -bs, bs + bus;  // eq. (5)
  f.k << ks, -ks, -ks, ks + kus;  // eq. (6)
  f.l << 0, -1, kus, 1;           // eq. (7)
  f.n << 0, 0, bus, 0;            // eq. (8)
  return f;
}

lti::StateSpace PlantModel(const QuarterCar& car) {
  car.Validate();
  const SecondOrderForm f = MatricesOf(car);
  const Eigen::Matrix2d minv = f.m.inverse();
  // ẋ = M⁻¹ξ₂ + M⁻¹N·u ;  ξ̇₂ = −K·x − B·ẋ + L·u
  const Eigen::Matrix2d vel_u = minv * f.n;
  lti::StateSpace s;
  s.a = MatrixXd::Zero(4, 4);
  s.a.topRightCorner(2, 2) = minv;
  s.a.bottomLeftCorner(2, 2) = -f.k;
  s.a.bottomRightCorner(2, 2) = -f.b * minv;
  s.b.resize(4, 2);
  s.b << vel_u, f.l - f.b * vel_u;
  // Outputs as rows over [x; ξ₂] and u.
  const Eigen::RowVector2d diff(1.0, -1.0);
  s.c = MatrixXd::Zero(kPlantOutputCount, 4);
  s.d = MatrixXd::Zero(kPlantOutputCount, 2);
  // rel
  s.c.block(kRel, 0, 1, 2) = diff;
  // rel̇ = [1 −1]·ẋ
  s.c.block(kRelVelocity, 2, 1, 2) = diff * minv;
  s.d.row(kRelVelocity) = diff * vel_u;
  // f_r = Ks·rel + Bs·rel̇
  const double ks = car.suspension_stiffness_Npm, bs = car.suspension_damping_Nspm;
  s.c.row(kPassiveForce) = ks * s.c.row(kRel) + bs * s.c.row(kRelVelocity);
  s.d.row(kPassiveForce) = bs * s.d.row(kRelVelocity);
  // z̈_s = ξ̇₂(0)/Ms, the first row of −K·x − B·ẋ + L·u (N has a zero first row).
  s.c.row(kSprungAccel) = s.a.row(2) / car.sprung_mass_kg;
  s.d.row(kSprungAccel) = s.b.row(2) / car.sprung_mass_kg;
  // z_us − z_r
  s.c(kTyreDeflection, 1) = 1.0;
  s.d(kTyreDeflection, kRoad) = -1.0;
  return s;
}

Eigen::Matrix2cd TransferMatrix(const QuarterCar& car, std::complex<double> s) {
  const SecondOrderForm f = MatricesOf(car);
  using C2 = Eigen::Matrix2cd;
  const C2 dyn = s * s * f.m.cast<std::complex<double>>() + s * f.b.cast<std::complex<double>>() +
                 f.k.cast<std::complex<double>>();
  const C2 g = dyn.inverse() * (f.l.cast<std::complex<double>>() + s * f.n.cast<std::complex<double>>());  // eq. (13)
  Eigen::Vector2cd left(1.0, s * car.suspension_damping_Nspm + car.suspension_stiffness_Npm);
  Eigen::RowVector2cd diff(1.0, -1.0);
  return left * (diff * g);  // eq. (20)
}

Eigen::Vector2d UndampedNaturalFrequencies(const QuarterCar& car) {
  const SecondOrderForm f = MatricesOf(car);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(f.k, f.m);
  return es.eigenvalues().cwiseSqrt();
}

std::vector<std::string> OutsideVehicleRanges(const QuarterCar& car) {
  car.Validate();
  constexpr double kBodyHz[] = {0.3, 8.0}, kHopHz[] = {3.0, 50.0}, kMaxDampingRatio = 3.0;
  const auto value = [](const char* name, double v, const char* unit) {
    return std::string(name) + " " + ToText(v) + " " + unit;
  };
  const std::string ms = value("sprung_mass_kg", car.sprung_mass_kg, "kg"),
                    mus = value("unsprung_mass_kg", car.unsprung_mass_kg, "kg"),
                    ks = value("suspension_stiffness_Npm", car.suspension_stiffness_Npm, "N/m"),
                    kus = value("tyre_stiffness_Npm", car.tyre_stiffness_Npm, "N/m");
  std::vector<std::string> found;
  const auto range = [&found](const char* mode, double hz, const double(&limits)[2], const std::string& rests_on) {
    if (hz >= limits[0] && hz <= limits[1]) return;
    const std::string where = !std::isfinite(hz) ? "is not a finite frequency, outside"
                              : hz < limits[0]   ? "is at " + ToText(hz, 3) + " Hz, below"
                                                 : "is at " + ToText(hz, 3) + " Hz, above";
    found.push_back("the " + std::string(mode) + " mode (undamped) " + where + " the " + ToText(limits[0]) + "–" +
                    ToText(limits[1]) + " Hz of road and race vehicles: check " + rests_on + ", and their units");
  };
  const Eigen::Vector2d hz = UndampedNaturalFrequencies(car) / (2.0 * M_PI);
  range("body", hz(0), kBodyHz, ms + ", " + ks + " and " + kus);
  range("wheel-hop", hz(1), kHopHz, mus + ", " + ks + " and " + kus);
  const auto ratio = [&found](const char* what, double ratio, const std::string& damping) {
    if (ratio <= kMaxDampingRatio) return;
    found.push_back(std::string(what) + " damping ratio is " + ToText(ratio, 3) + ", above the " +
                    ToText(kMaxDampingRatio) + " of road and race vehicles: check " + damping + ", and its unit");
  };
  ratio("the body's",
        car.suspension_damping_Nspm / (2.0 * std::sqrt(car.suspension_stiffness_Npm * car.sprung_mass_kg)),
        value("suspension_damping_Nspm", car.suspension_damping_Nspm, "N·s/m"));
  ratio("the tyre's", car.tyre_damping_Nspm / (2.0 * std::sqrt(car.tyre_stiffness_Npm * car.unsprung_mass_kg)),
        value("tyre_damping_Nspm", car.tyre_damping_Nspm, "N·s/m"));
  return found;
}

StaticDeflection StaticDeflectionUnderGravity(const QuarterCar& car, double gravity_mps2) {
  return {car.sprung_mass_kg * gravity_mps2 / car.suspension_stiffness_Npm,
          (car.sprung_mass_kg + car.unsprung_mass_kg) * gravity_mps2 / car.tyre_stiffness_Npm};
}

Modes NaturalModes(const QuarterCar& car) {
  car.Validate();
  const Eigen::VectorXcd l = Eigen::EigenSolver<Eigen::MatrixXd>(PlantModel(car).a).eigenvalues();
  // Complex pairs (one mode each, upper half-plane) and real roots (paired by size when a mode is overdamped).
  std::vector<Mode> modes;
  std::vector<double> real_roots;
  for (Eigen::Index i = 0; i < l.size(); ++i) {
    if (std::abs(l(i).imag()) > 1e-9 * std::abs(l(i))) {
      if (l(i).imag() > 0.0) modes.push_back({std::abs(l(i)) / (2.0 * M_PI), -l(i).real() / std::abs(l(i))});
    } else {
      real_roots.push_back(std::abs(l(i).real()));
    }
  }
  std::sort(real_roots.begin(), real_roots.end());
  for (std::size_t i = 0; i + 1 < real_roots.size(); i += 2) modes.push_back({real_roots[i] / (2.0 * M_PI), 1.0});
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) { return a.frequency_hz < b.frequency_hz; });
  if (modes.size() != 2) throw std::runtime_error("NaturalModes: the quarter car did not give two modes");
  return {modes[0], modes[1]};
}

}  // namespace dampsel::model

// The damper formats engineers exchange: Chrono suspension JSON and
// Adams/TeimOrbit damper property files (.dpr). Both read into one signed
// curve in dampsel's convention (velocity > 0 is extension/rebound, force > 0
// resists it) and write from one, so that export then import gives the
// same points. Reading says what it did (a formula sampled, a map column
// taken, an origin point dropped); it never assumes a unit.
#pragma once

#include <string>
#include <vector>

#include "catalogue/catalogue.h"
#include "damper/curve.h"

namespace dampsel::catalogue {

struct ExchangeCurve {
  std::vector<double> velocity_mps, force_N;  // signed, velocity increasing, no point at 0
  std::string name;                           // what the file calls it, if anything
  std::vector<std::string> notes;             // what reading it did
};

/// The speeds at which a Chrono damping law (linear or degressive) is
/// sampled into points, in each direction.
const std::vector<double>& ChronoSampleSpeeds();

/// A Chrono damper: a standalone object or the "Shock" object of a
/// suspension file (comments allowed, as Chrono reads them). One of
/// "Damping Curve Data" ([[v, F], …]), "Damping Coefficient" (linear, or
/// degressive with "Degressivity Compression" and "Degressivity Expansion":
/// F = c·v/(1 + d·|v|)), or "Map Data" against "Deformation" (the column
/// nearest mid-stroke is taken). Throws std::invalid_argument "path: …".
ExchangeCurve ParseChronoJson(const std::string& path, const std::string& text);

/// One row, chosen by its id, of a table of Chrono damping laws read out of
/// Chrono's vehicle models (chrono_damper_models.csv: id, model = linear |
/// degressive | bilinear_midstroke, c_comp_Ns_per_m, degr_comp_s_per_m,
/// c_reb_Ns_per_m, degr_reb_s_per_m, and others kept as provenance; SI,
/// quoted fields allowed). The law is sampled as for "Damping Coefficient".
/// Throws std::invalid_argument "path:line: …", or "path: …" naming the
/// rows when there is no such id.
ExchangeCurve ParseChronoModelRow(const std::string& path, const std::string& text, const std::string& id);

/// An Adams/TeimOrbit damper property file: its [UNITS] block (LENGTH,
/// FORCE, TIME; required) and [CURVE] table of velocity and force.
/// Throws std::invalid_argument "path:line: …".
ExchangeCurve ParseAdamsDpr(const std::string& path, const std::string& text);

/// Whether text looks like each format (for --format auto). A .dpr: it
/// starts with '$' or [MDI_HEADER], or has a [CURVE] block header on a line.
bool LooksLikeChronoJson(const std::string& text);
bool LooksLikeAdamsDpr(const std::string& text);
bool LooksLikeChronoModelTable(const std::string& text);

/// The curve's points (both branches, measured speeds) as an ExchangeCurve.
ExchangeCurve FromCurve(const damper::Curve& curve, std::string name);

/// {"Name", "Comment", "Damping Curve Data"}: m/s and N, Chrono's convention.
std::string WriteChronoJson(const ExchangeCurve& curve, const std::string& comment);
/// A .dpr with [UNITS] mm, newton, second (velocity in mm/s).
std::string WriteAdamsDpr(const ExchangeCurve& curve, const std::string& comment);
/// The long format (schemas/curve-files.md): velocity_mps,force_N rows in
/// dampsel's signed convention; the name in a comment (import with --setting).
std::string WriteSignedCsv(const ExchangeCurve& curve, const std::string& comment);
/// dampsel's own format (dampsel-curves/1, schemas/curve-files.md): the
/// damper's record (make, model, valving, adjustable, stroke, kind, licence,
/// notes, adjusters) and the settings with their labels, adjuster values and
/// points, so that `import curves` needs no flag to take it back. A branch a
/// setting lacks is left out. Numbers are written to round-trip exactly.
std::string WriteCurvesJson(const DamperInfo& damper, const std::vector<SettingRow>& settings,
                            const std::string& comment);

}  // namespace dampsel::catalogue

#include "cli/paper.h"

#include <cmath>

#include "report/json.h"
#include "report/paper.h"

namespace dampsel::cli {

Command SetupPaper(CLI::App& parent, PaperOptions* o) {
  CLI::App* app = parent.add_subcommand("paper", "Reproduce every number of the seed paper (da Silva & Leonardi)");
  app->add_flag("--json", o->json, "Print JSON instead of a table");
  app->add_option("--controller", o->controller,
                  "Step tests with paper (the paper's loop) | two-dof (its feedback plus a feedforward)")
      ->check(CLI::IsMember({"paper", "two-dof"}))
      ->capture_default_str();
  return {app, [o](std::ostream& out) { return RunPaper(*o, out); }};
}

int RunPaper(const PaperOptions& o, std::ostream& out) {
  sim::LoopOptions loop;
  loop.kind = sim::ParseControllerKind(o.controller);
  const report::PaperReproduction rep = report::ReproducePaper({}, {}, loop);
  if (o.json) {
    Json rows = Json::array();
    for (const auto& r : rep.rows) {
      Json x = {{"item", r.item}, {"unit", r.unit}};
      x["paper"] = r.paper_value ? Json(*r.paper_value) : Json(r.paper_text);
      x["dampsel"] = r.dampsel_value;
      if (r.paper_value) x["difference"] = r.dampsel_value - *r.paper_value;
      x["note"] = r.note;
      rows.push_back(std::move(x));
    }
    out << Json{{"controller", o.controller}, {"rows", rows}}.dump() << '\n';
    return kExitOk;
  }
  out << "Reproduction of 'Impedance control applied to the selection of a passive shock absorber'\n"
         "Quarter car of the paper (Ms 243 kg, Mus 40 kg, Bs 370 N·s/m, Bus 414 N·s/m, Ks 14671 N/m, "
         "Kus 124660 N/m);\nH2 mixed sensitivity, W1 = 1e3/(0.01s + 1), W3 = 0.01s + 1, designed on the nominal "
         "reference;\nstep tests: 10 mm road step, 2 s, controller fixed, reference I1 changed at run time";
  if (loop.kind != sim::ControllerKind::kPaper) out << ", through the two-dof controller (not the paper's)";
  out << ".\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : rep.rows) {
    std::string diff = "-";
    if (r.paper_value) {
      const double d = r.dampsel_value - *r.paper_value;
      diff = ToText(d, 4);
      if (*r.paper_value != 0.0) diff += " (" + ToText(100.0 * d / std::abs(*r.paper_value), 3) + " %)";
    }
    rows.push_back(
        {r.item + (r.unit.empty() ? "" : " [" + r.unit + "]"), r.paper_text, ToText(r.dampsel_value, 7), diff, r.note});
  }
  PrintTable(out, {"item", "paper", "dampsel", "difference", "note"}, rows);
  return kExitOk;
}

}  // namespace dampsel::cli

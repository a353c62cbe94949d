#include "cli/paper.h"

#include "report/paper.h"

namespace dampsel::cli {

Command SetupPaper(CLI::App& parent, PaperOptions* o) {
  CLI::App* app = parent.add_subcommand("paper", "Reproduce every number of the seed paper (da Silva & Leonardi)");
  app->add_flag("--json", o->json, "Print JSON instead of a table");
  app->add_flag("--wide", o->wide, "The notes and absolute differences in the table (the default fits 120 columns)");
  app->add_option("--controller", o->controller,
                  "Step tests with paper (the paper's loop) | two-dof (its feedback plus a feedforward)")
      ->check(CLI::IsMember({"paper", "two-dof"}))
      ->capture_default_str();
  return {app, [o](std::ostream& out) { return RunPaper(*o, out); }};
}

int RunPaper(const PaperOptions& o, std::ostream& out) {
  sim::LoopOptions loop;
  loop.kind = sim::ParseControllerKind(o.controller);
  report::Write(report::PaperOutput{o.controller, report::ReproducePaper({}, {}, loop).rows}, report::FormatOf(o.json),
                out, {o.wide});
  return kExitOk;
}

}  // namespace dampsel::cli

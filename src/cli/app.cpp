#include "cli/app.h"

#include <glog/logging.h>

#include <algorithm>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/catalogue_commands.h"
#include "cli/comfort.h"
#include "cli/common.h"
#include "cli/design.h"
#include "cli/emulate.h"
#include "cli/export.h"
#include "cli/paper.h"
#include "cli/rank.h"
#include "cli/report.h"
#include "cli/ride.h"
#include "cli/rig.h"
#include "cli/runs.h"
#include "cli/simulate.h"
#include "cli/vehicles.h"
#include "common/errors.h"

namespace dampsel::cli {

void SetSolverLogging(bool verbose) {
  // glog, which Ceres logs through, is initialized once per process; before
  // that it prints "Logging before InitGoogleLogging" to stderr. Quiet means
  // nothing below FATAL: Ceres logs a failed solve as an ERROR ("Terminating:
  // Number of consecutive invalid steps ...") although it is a result that
  // dampsel reports itself (its termination and message), so the line only
  // repeated it, raw, on stderr.
  static std::once_flag once;
  std::call_once(once, [] {
    if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("dampsel");
  });
  FLAGS_logtostderr = true;
  FLAGS_minloglevel = verbose ? google::GLOG_INFO : google::GLOG_FATAL;
}

namespace {

// Why argument i is not UTF-8 text without control characters (a tab or CR
// included), with the argument before it (text: Main checks them in order);
// empty when it is text. A make or a setting label that is not text would be
// stored in the catalogue and break every later JSON output (which must be
// UTF-8), or garble a table.
std::string NonTextArgument(const std::vector<std::string>& args, std::size_t i) {
  const std::size_t at = FirstNonNameByte(args[i]);
  if (at == 0) return "";
  return "argument " + std::to_string(i + 1) + (i > 0 ? " (after " + args[i - 1] + ")" : "") + ": " +
         DescribeNonTextByte(args[i], at);
}

}  // namespace

int ReportFailure(const std::exception_ptr& error, std::ostream& err) {
  try {
    std::rethrow_exception(error);
  } catch (const std::invalid_argument& e) {
    err << "dampsel: error: " << e.what() << '\n';
    return kExitUsageError;
  } catch (const InternalError& e) {
    err << "dampsel: internal error: " << e.what()
        << "\nThis is a defect in dampsel, not in the input: please report it with the command that gave it.\n";
    return kExitInternalError;
  } catch (const nlohmann::json::type_error& e) {
    // 316: a string that is not UTF-8, which JSON cannot carry: a name that
    // a dampsel before 2026-12-17 stored unchecked (every input is checked now).
    if (e.id == 316) {
      err << "dampsel: error: the JSON output would carry text that is not UTF-8 (" << e.what()
          << "): a name stored by a dampsel before 2026-12-17; dampsel db check --db FILE finds it\n";
    } else {
      err << "dampsel: error: " << e.what() << '\n';
    }
    return kExitRuntimeError;
  } catch (const std::exception& e) {
    err << "dampsel: error: " << e.what() << '\n';
    return kExitRuntimeError;
  }
}

int Main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"dampsel: passive damper selection by impedance-controlled emulation"};
  app.set_version_flag("--version", std::string("dampsel ") + DAMPSEL_VERSION);
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Let the solvers' own logs through (Ceres, via glog) on stderr");
  app.parse_complete_callback([&verbose] { SetSolverLogging(verbose); });

  DesignOptions design;
  SimulateOptions simulate;
  PaperOptions paper;
  ImportCurvesOptions import_curves;
  ImportDynoOptions import_dyno;
  ListOptions list;
  ShowOptions show;
  RideOptions ride;
  EmulateOptions emulate;
  ReportOptions report;
  VehiclesOptions vehicles;
  ComfortOptions comfort;
  ExportOptions export_options;
  RankCliOptions rank;
  RunsOptions runs;
  ImportRigOptions import_rig;
  FitOptions fit;
  MatchOptions match;
  DbOptions db_check, db_build, db_init, db_delete;
  std::vector<Command> commands = {
      SetupDesign(app, &design),     SetupSimulate(app, &simulate), SetupPaper(app, &paper),
      SetupList(app, &list),         SetupShow(app, &show),         SetupRide(app, &ride),
      SetupRank(app, &rank),         SetupRuns(app, &runs),         SetupFit(app, &fit),
      SetupMatch(app, &match),       SetupEmulate(app, &emulate),   SetupReport(app, &report),
      SetupVehicles(app, &vehicles), SetupComfort(app, &comfort),   SetupExport(app, &export_options)};
  CLI::App* import = app.add_subcommand("import", "Import curves, dyno runs or rig records into a catalogue");
  import->require_subcommand(1);
  commands.push_back(SetupImportCurves(*import, &import_curves));
  commands.push_back(SetupImportDyno(*import, &import_dyno));
  commands.push_back(SetupImportRig(*import, &import_rig));
  for (Command& c : SetupDb(app, &db_check, &db_build, &db_init, &db_delete)) commands.push_back(std::move(c));
  DecimalIntegers(&app);
  std::vector<std::string> top;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) top.push_back(sub->get_name());
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (const std::string bad = NonTextArgument(args, i); !bad.empty()) {
      err << "dampsel: error: " << bad << "; arguments must be UTF-8 text without control characters\n";
      return kExitUsageError;
    }
  }
  if (!args.empty() && !args[0].empty() && args[0][0] != '-' &&
      std::find(top.begin(), top.end(), args[0]) == top.end()) {
    err << "dampsel: error: unknown command '" << args[0] << "' (expected one of:";
    for (const std::string& c : top) err << ' ' << c;
    err << ")\n";
    return kExitUsageError;
  }
  // CLI11's own refusals (a value that is not a number, a missing or unknown
  // option, a file that cannot be written) in dampsel's form, naming the
  // command whose help lists the options.
  app.failure_message([&app](const CLI::App*, const CLI::Error& e) {
    std::string command = "dampsel";
    for (const CLI::App* at = &app; !at->get_subcommands().empty();) {
      at = at->get_subcommands().front();
      command += ' ' + at->get_name();
    }
    return "dampsel: error: " + std::string(e.what()) + "\nRun '" + command + " --help' for its options.\n";
  });
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last-first
    app.parse(reversed);
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run(out);
    }
    return kExitUsageError;
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err) == 0 ? kExitOk : kExitUsageError;
  } catch (...) {
    return ReportFailure(std::current_exception(), err);
  }
}

}  // namespace dampsel::cli

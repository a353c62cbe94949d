#include "cli/app.h"

#include <algorithm>
#include <stdexcept>

#include "cli/common.h"
#include "cli/design.h"
#include "cli/paper.h"
#include "cli/simulate.h"

namespace dampsel::cli {

int Main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"dampsel: passive damper selection by impedance-controlled emulation"};
  app.set_version_flag("--version", std::string("dampsel ") + DAMPSEL_VERSION);
  app.require_subcommand(1);

  DesignOptions design;
  SimulateOptions simulate;
  PaperOptions paper;
  const std::vector<Command> commands = {SetupDesign(app, &design), SetupSimulate(app, &simulate),
                                         SetupPaper(app, &paper)};
  if (!args.empty() && !args[0].empty() && args[0][0] != '-' && std::none_of(commands.begin(), commands.end(),
                                                                          [&](const Command& c) { return c.app->check_name(args[0]); })) {
    err << "dampsel: error: unknown command '" << args[0] << "' (expected one of:";
    for (const Command& c : commands) err << ' ' << c.app->get_name();
    err << ")\n";
    return kExitUsageError;
  }
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last-first
    app.parse(reversed);
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run(out);
    }
    return kExitUsageError;
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err) == 0 ? kExitOk : kExitUsageError;
  } catch (const std::invalid_argument& e) {
    err << "dampsel: error: " << e.what() << '\n';
    return kExitUsageError;
  } catch (const std::exception& e) {
    err << "dampsel: error: " << e.what() << '\n';
    return kExitRuntimeError;
  }
}

}  // namespace dampsel::cli

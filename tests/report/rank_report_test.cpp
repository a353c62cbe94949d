// The rank report opened in a real browser: headless Chromium loads the file
// offline, and the DOM it renders must hold every plot as a non-empty SVG,
// with nothing logged at error level.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../cli/invoke.h"

namespace dampsel::report {
namespace {

namespace fs = std::filesystem;

// Runs a shell command; stdout into `out`, the exit status returned.
int RunCommand(const std::string& command, std::string* out) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out->append(buf.data(), n);
  return pclose(pipe);
}

TEST(RankReport, OpensInHeadlessChromiumWithEveryPlotRendered) {
  const fs::path dir = fs::temp_directory_path() / "dampsel_rank_report_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string html = (dir / "rank.html").string(), log = (dir / "chromium.log").string();
  const auto r = cli::testing::Invoke({"rank", "--max-extrapolation", "1", "--pareto", "3", "--top", "3", "--html", html});
  ASSERT_EQ(r.code, 0) << r.err;
  std::string dom;
  const int status = RunCommand("chromium --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir=" + (dir / "profile").string() +
                             " --enable-logging=stderr --v=0 --dump-dom file://" + html + " 2>" + log,
                         &dom);
  ASSERT_EQ(status, 0) << "chromium failed (tools/install-deps.sh installs it); its log: " << log;
  // F–v, the Pareto front, three velocity distributions, two transmissibilities.
  int plots = 0;
  for (auto p = dom.find("<svg"); p != std::string::npos; p = dom.find("<svg", p + 1)) {
    const auto end = dom.find("</svg>", p);
    ASSERT_NE(end, std::string::npos) << "an unterminated <svg> at " << p;
    const std::string svg = dom.substr(p, end - p);
    EXPECT_TRUE(svg.find("<polyline") != std::string::npos || svg.find("<circle") != std::string::npos) << "empty plot: " << svg.substr(0, 200);
    EXPECT_EQ(svg.find("no data to plot"), std::string::npos) << svg.substr(0, 200);
    ++plots;
  }
  EXPECT_EQ(plots, 7);
  EXPECT_NE(dom.find("<h2>Ranking</h2>"), std::string::npos);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::string line;
  while (std::getline(text, line)) {
    // Console messages of the page, and page errors; the sandbox's own D-Bus
    // complaints are about the machine, not the page.
    EXPECT_EQ(line.find("CONSOLE"), std::string::npos) << line;
    EXPECT_EQ(line.find("Uncaught"), std::string::npos) << line;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dampsel::report

// The HTML reports opened in a real browser: headless Chromium loads each
// file offline, and the DOM it renders must hold every plot as a non-empty
// SVG, with nothing logged by the page.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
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

// Opens `html` in headless Chromium and returns the number of plots it
// rendered; each must be a non-empty SVG, and the page must log nothing.
int RenderedPlots(const fs::path& dir, const std::string& html) {
  const std::string log = (dir / "chromium.log").string();
  std::string dom;
  int status = 0;
  // Under heavy load headless Chromium has once exited 0 with an empty DOM
  // (seen in session 5): an empty dump is Chromium's, not the page's, so it
  // is tried again, at most twice. A page that renders wrong still fails.
  for (int attempt = 0; attempt < 3 && dom.find("</html>") == std::string::npos; ++attempt) {
    dom.clear();
    status = RunCommand(
        "chromium --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir=" + (dir / "profile").string() +
            " --enable-logging=stderr --v=0 --dump-dom file://" + html + " 2>" + log,
        &dom);
  }
  EXPECT_EQ(status, 0) << "chromium failed (tools/install-deps.sh installs it); its log: " << log;
  int plots = 0;
  for (auto p = dom.find("<svg"); p != std::string::npos; p = dom.find("<svg", p + 1)) {
    const auto end = dom.find("</svg>", p);
    if (end == std::string::npos) {
      ADD_FAILURE() << "an unterminated <svg> at " << p;
      break;
    }
    const std::string svg = dom.substr(p, end - p);
    EXPECT_TRUE(svg.find("<polyline") != std::string::npos || svg.find("<circle") != std::string::npos)
        << "empty plot: " << svg.substr(0, 200);
    EXPECT_EQ(svg.find("no data to plot"), std::string::npos) << svg.substr(0, 200);
    ++plots;
  }
  EXPECT_NE(dom.find("</h1>"), std::string::npos);
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    // Console messages and errors of the page; the sandbox's own D-Bus
    // complaints are about the machine, not the page.
    EXPECT_EQ(line.find("CONSOLE"), std::string::npos) << line;
    EXPECT_EQ(line.find("Uncaught"), std::string::npos) << line;
  }
  return plots;
}

class HtmlReports : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dampsel_html_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(HtmlReports, RankReportRendersEveryPlotInChromium) {
  const std::string html = (dir_ / "rank.html").string();
  const auto r =
      cli::testing::Invoke({"rank", "--max-extrapolation", "1", "--pareto", "3", "--top", "3", "--html", html});
  ASSERT_EQ(r.code, 0) << r.err;
  // F–v, the Pareto front, two velocity distributions of the random roads,
  // the bump's velocity histogram, two transmissibilities.
  EXPECT_EQ(RenderedPlots(dir_, html), 7);
  std::ifstream page(html);
  const std::string text((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Damper velocity over 50 mm bump at 10 m/s"), std::string::npos);
  // With --verify: the emulation traces of the verified candidates too.
  const auto v = cli::testing::Invoke(
      {"rank", "--max-extrapolation", "1", "--top", "2", "--kind", "measured,digitized", "--verify", "--html", html});
  ASSERT_EQ(v.code, 0) << v.err;
  // No --pareto this time: 7 − 1 plots, then for each of the three scenarios the reference against the
  // emulated acceleration and the actuator force.
  EXPECT_EQ(RenderedPlots(dir_, html), 12);
  std::ifstream verified(html);
  const std::string vtext((std::istreambuf_iterator<char>(verified)), std::istreambuf_iterator<char>());
  EXPECT_NE(vtext.find("Verification: the emulation on the test vehicle"), std::string::npos);
}

TEST_F(HtmlReports, DamperReportRendersCurvesAndTheAdjusterMapInChromium) {
  const std::string html = (dir_ / "show.html").string();
  const auto r = cli::testing::Invoke({"show", "1", "--html", html});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(RenderedPlots(dir_, html), 3);  // every setting's curve, force against LS, against HS
  const auto fixed = cli::testing::Invoke({"show", "3", "--html", html});
  ASSERT_EQ(fixed.code, 0) << fixed.err;
  EXPECT_EQ(RenderedPlots(dir_, html), 1);  // not adjustable: no adjuster map
  const auto dyno = cli::testing::Invoke({"show", "4", "--html", html});
  ASSERT_EQ(dyno.code, 0) << dyno.err;
  EXPECT_EQ(RenderedPlots(dir_, html), 3);  // every run's curve, the F–x loops, the F–v loops
  std::ifstream page(html);
  const std::string text((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Force against displacement"), std::string::npos);
  EXPECT_EQ(cli::testing::Invoke({"show", "1", "--html", (dir_ / "no" / "such" / "dir.html").string()}).code, 2);
}

TEST_F(HtmlReports, EmulationReportRendersItsTracesInChromium) {
  const std::string html = (dir_ / "emulate.html").string();
  const auto r =
      cli::testing::Invoke({"emulate", "--damper", "2", "--setting", "0-4.3", "--duration", "10", "--html", html});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(RenderedPlots(dir_, html), 3);  // body acceleration, working space, actuator force
  // A lead-ratio search that gave ratios up says which it kept and tabulates them.
  const std::string steep = (dir_ / "emulate_usc.html").string();
  ASSERT_EQ(cli::testing::Invoke({"emulate", "--damper", "4", "--setting", "t1_2_2_24_24_s5_n10_100psi", "--road",
                                  "iso8608:D", "--speed", "10", "--duration", "10", "--html", steep})
                .code,
            0);
  std::ifstream in(steep);
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("Lead ratios tried: 8 was kept"), std::string::npos);
  EXPECT_NE(page.find("<td>16</td><td>0.21</td><td>2.18</td>"), std::string::npos);
}

TEST_F(HtmlReports, FitReportRendersDeflectionAndForceInChromium) {
  const std::string rec = (dir_ / "ride.csv").string(), db = (dir_ / "rig.sqlite").string();
  const std::string html = (dir_ / "fit.html").string();
  ASSERT_EQ(cli::testing::Invoke({"ride", "--linear-damping", "1500", "--duration", "20", "--record", rec}).code, 0);
  ASSERT_EQ(cli::testing::Invoke({"import", "rig", rec, "--db", db, "--name", "ride"}).code, 0);
  const auto r = cli::testing::Invoke({"fit", "ride", "--db", db, "--model", "linear", "--html", html});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(RenderedPlots(dir_, html), 3);  // deflection over time, its residual, force against velocity
}

TEST_F(HtmlReports, MatchReportRendersTheLawsAndTheWeightsInChromium) {
  const std::string rec = (dir_ / "ride.csv").string(), db = (dir_ / "mine.sqlite").string();
  const std::string html = (dir_ / "match.html").string();
  ASSERT_EQ(cli::testing::Invoke({"db", "init", "--db", db}).code, 0);
  ASSERT_EQ(cli::testing::Invoke({"ride", "--linear-damping", "1500", "--duration", "20", "--record", rec}).code, 0);
  ASSERT_EQ(cli::testing::Invoke({"import", "rig", rec, "--db", db, "--name", "ride"}).code, 0);
  const auto r = cli::testing::Invoke({"match", "ride", "--db", db, "--top", "4", "--html", html});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(RenderedPlots(dir_, html), 2);  // the laws against the reference, the velocity weights
  std::ifstream in(html);
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("fitted reference D̄(v)"), std::string::npos);
  EXPECT_NE(page.find("Nearest dampers"), std::string::npos);
}

TEST_F(HtmlReports, RideReportRendersItsTracesInChromium) {
  const std::string html = (dir_ / "ride.html").string();
  const auto r =
      cli::testing::Invoke({"ride", "--damper", "2", "--setting", "0-4.3", "--duration", "20", "--html", html});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(RenderedPlots(dir_, html), 3);  // body acceleration with Wk, working space, tyre force
  const auto exact = cli::testing::Invoke({"ride", "--linear-damping", "1000", "--method", "exact", "--html", html});
  EXPECT_EQ(exact.code, 2);
  EXPECT_NE(exact.err.find("--html needs --method time"), std::string::npos) << exact.err;
}

}  // namespace
}  // namespace dampsel::report

// bench_report: writes benchmarks/REPORT.md and REPORT.html from Google
// Benchmark JSON results (--benchmark_out, repetitions with aggregates) and
// benchmarks/targets.json. tools/bench.sh runs the programs and then this, so
// the figures in the report are the ones measured, never copied by hand.
//
// Usage: bench_report --targets FILE --md FILE --html FILE [--readme FILE]
//                     [--commit TEXT] RESULT.json...
// With --readme, the part of FILE between the lines "<!-- bench_report:begin -->"
// and "<!-- bench_report:end -->" is replaced by the machine and the targets.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/output_file.h"
#include "common/text.h"
#include "report/html.h"

namespace {

using nlohmann::json;

struct Measured {
  std::string program;
  double real_s = NAN, cpu_s = NAN, cv = NAN;  // medians over the repetitions; cv of the real time
  double per_second = NAN;                     // items_per_second (median)
  int repetitions = 0;
  std::map<std::string, double> counters;  // user counters of the median
};

double Seconds(double value, const std::string& unit) {
  if (unit == "ns") return value * 1e-9;
  if (unit == "us") return value * 1e-6;
  if (unit == "ms") return value * 1e-3;
  if (unit == "s") return value;
  throw std::invalid_argument("unknown time_unit '" + unit + "'");
}

// 3 significant figures in the unit that suits: 80.5 µs, 2.39 ms, 1.49 s.
std::string Time(double s) {
  if (!std::isfinite(s)) return "–";
  if (s < 1e-6) return dampsel::ToText(s * 1e9, 3) + " ns";
  if (s < 1e-3) return dampsel::ToText(s * 1e6, 3) + " µs";
  if (s < 1.0) return dampsel::ToText(s * 1e3, 3) + " ms";
  return dampsel::ToText(s, 3) + " s";
}

std::string Rate(double per_s, const std::string& unit) {
  if (!std::isfinite(per_s)) return "–";
  if (per_s >= 1e6) return dampsel::ToText(per_s / 1e6, 3) + " M " + unit;
  if (per_s >= 1e3) return dampsel::ToText(per_s / 1e3, 3) + " k " + unit;
  return dampsel::ToText(per_s, 3) + " " + unit;
}

// A run's name without the segments Google Benchmark adds for its own
// settings ("BM_Job/0/iterations:3/real_time" → "BM_Job/0"), as targets.json
// names it.
std::string BaseName(const std::string& run_name) {
  std::string out;
  std::stringstream ss(run_name);
  for (std::string part; std::getline(ss, part, '/');) {
    if (part.find(':') != std::string::npos || part == "real_time" || part == "process_time" || part == "manual_time")
      continue;
    out += (out.empty() ? "" : "/") + part;
  }
  return out;
}

json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ": not JSON: " + e.what());
  }
}

std::string FirstLine(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) != 0) continue;
    std::string value = line.substr(line.find_first_of(":=") + 1);
    value.erase(0, value.find_first_not_of(" \t\""));
    value.erase(value.find_last_not_of(" \t\"") + 1);
    return value;
  }
  return "unknown";
}

struct Report {
  std::vector<std::string> machine;
  std::vector<std::vector<std::string>> targets;
  std::map<std::string, std::vector<std::vector<std::string>>> programs;
  int met = 0, missed = 0;
};

}  // namespace

int main(int argc, char** argv) try {
  std::string targets_path, md_path, html_path, readme_path, commit = "unknown";
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--targets")
      targets_path = value();
    else if (a == "--md")
      md_path = value();
    else if (a == "--html")
      html_path = value();
    else if (a == "--readme")
      readme_path = value();
    else if (a == "--commit")
      commit = value();
    else
      inputs.push_back(a);
  }
  if (targets_path.empty() || md_path.empty() || html_path.empty() || inputs.empty())
    throw std::invalid_argument(
        "usage: bench_report --targets FILE --md FILE --html FILE [--commit TEXT] RESULT.json...");

  std::map<std::string, Measured> measured;
  std::vector<std::string> order;
  json context;
  for (const std::string& path : inputs) {
    const json j = ReadJson(path);
    if (context.is_null()) context = j.at("context");
    const std::string program = j.at("context").value("executable", path);
    for (const json& b : j.at("benchmarks")) {
      if (b.value("run_type", "") != "aggregate") continue;
      const std::string name = BaseName(b.at("run_name"));
      const std::string aggregate = b.at("aggregate_name");
      Measured& m = measured[name];
      if (m.program.empty()) order.push_back(name);
      m.program = program.substr(program.find_last_of('/') + 1);
      m.repetitions = b.value("repetitions", 0);
      if (aggregate == "median") {
        m.real_s = Seconds(b.at("real_time"), b.at("time_unit"));
        m.cpu_s = Seconds(b.at("cpu_time"), b.at("time_unit"));
        if (b.contains("items_per_second")) m.per_second = b.at("items_per_second");
        static const std::vector<std::string> standard = {"name",       "family_index",     "per_family_instance_index",
                                                          "run_name",   "run_type",         "repetitions",
                                                          "threads",    "aggregate_name",   "aggregate_unit",
                                                          "iterations", "real_time",        "cpu_time",
                                                          "time_unit",  "items_per_second", "repetition_index"};
        for (const auto& [k, v] : b.items()) {
          if (v.is_number() && std::find(standard.begin(), standard.end(), k) == standard.end()) m.counters[k] = v;
        }
      } else if (aggregate == "cv") {
        m.cv = b.at("real_time");  // a fraction (aggregate_unit "percentage")
      }
    }
  }
  if (measured.empty()) throw std::invalid_argument("no aggregate results: run with --benchmark_repetitions >= 2");

  Report r;
  r.machine = {
      "CPU: " + FirstLine("/proc/cpuinfo", "model name") + ", " + std::to_string(context.value("num_cpus", 0)) +
          " logical CPUs at " + std::to_string(context.value("mhz_per_cpu", 0)) + " MHz (as Google Benchmark reads it)",
      "OS: " + FirstLine("/etc/os-release", "PRETTY_NAME"),
      "Compiler: g++ " + std::string(__VERSION__) + ", CMake Release (-O3), no -march flags",
      "Commit: " + commit + "; run started " + context.value("date", std::string("?")),
      "Load average at the start: " + (context.contains("load_avg") && context["load_avg"].size() == 3
                                           ? dampsel::ToText(context["load_avg"][0].get<double>(), 3) + ", " +
                                                 dampsel::ToText(context["load_avg"][1].get<double>(), 3) + ", " +
                                                 dampsel::ToText(context["load_avg"][2].get<double>(), 3)
                                           : std::string("unknown")),
  };

  std::map<std::string, std::string> what;
  const json targets = ReadJson(targets_path);
  for (const json& t : targets.at("benchmarks")) {
    const std::string name = t.at("name");
    what[name] = t.value("what", "");
    const bool has_target = (t.contains("per_second") && t["per_second"].contains("min")) ||
                            (t.contains("time_s") && t["time_s"].contains("max"));
    const auto it = measured.find(name);
    if (it == measured.end()) {
      std::string target;
      if (t.contains("per_second") && t["per_second"].contains("min"))
        target = "≥ " + Rate(t["per_second"]["min"].get<double>(), t["per_second"].value("unit", "items/s"));
      if (t.contains("time_s") && t["time_s"].contains("max"))
        target += (target.empty() ? "< " : "; < ") + Time(t["time_s"]["max"].get<double>());
      if (has_target) r.targets.push_back({name, what[name], "not run", "", target, "", ""});
      continue;
    }
    const Measured& m = it->second;
    std::string figure, target, baseline;
    bool ok = true;
    auto add_target = [&](const std::string& text, bool met) {
      target += (target.empty() ? "" : "; ") + text;
      ok = ok && met;
    };
    if (t.contains("per_second")) {
      const json& p = t["per_second"];
      const std::string unit = p.value("unit", "items/s");
      figure = Rate(m.per_second, unit);
      if (p.contains("min"))
        add_target("≥ " + Rate(p["min"].get<double>(), unit), m.per_second >= p["min"].get<double>());
    }
    if (t.contains("time_s") && t["time_s"].contains("max"))
      add_target("< " + Time(t["time_s"]["max"].get<double>()), m.real_s < t["time_s"]["max"].get<double>());
    if (has_target) (ok ? r.met : r.missed)++;
    if (t.contains("baseline")) {
      const std::string b = t["baseline"];
      const auto base = measured.find(b);
      baseline = base == measured.end() ? b + ": not run"
                                        : b + ": " + Time(base->second.real_s) + " (× " +
                                              dampsel::ToText(m.real_s / base->second.real_s, 3) + ")";
    }
    r.targets.push_back(
        {name, what[name], Time(m.real_s), figure, target, has_target ? (ok ? "met" : "NOT MET") : "", baseline});
  }
  for (const std::string& name : order) {
    const Measured& m = measured[name];
    std::string counters;
    for (const auto& [k, v] : m.counters) counters += (counters.empty() ? "" : ", ") + k + " " + dampsel::ToText(v, 4);
    r.programs[m.program].push_back({name, Time(m.real_s), Time(m.cpu_s),
                                     std::isfinite(m.cv) ? dampsel::ToText(100.0 * m.cv, 2) + " %" : "–",
                                     Rate(m.per_second, "/s"), counters, std::to_string(m.repetitions)});
  }

  const std::vector<std::string> target_header = {
      "benchmark", "what", "median", "figure", "target", "verdict", "baseline in the same run"};
  const std::vector<std::string> result_header = {"benchmark", "median real", "median CPU", "cv",
                                                  "items",     "counters",    "repetitions"};
  const std::string summary = std::to_string(r.met) + " targets met, " + std::to_string(r.missed) + " not met.";
  auto table = [](std::ostream& md, const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows) {
    for (const auto& h : header) md << "| " << h << ' ';
    md << "|\n";
    for (std::size_t i = 0; i < header.size(); ++i) md << "|---";
    md << "|\n";
    for (const auto& row : rows) {
      for (const auto& c : row) md << "| " << (c.empty() ? " " : c) << ' ';
      md << "|\n";
    }
  };
  // The machine and the targets, as REPORT.md and the README give them.
  auto summary_md = [&](std::ostream& md, const std::string& level) {
    md << level << " Machine\n\n";
    for (const auto& line : r.machine) md << "- " << line << '\n';
    md << '\n' << level << " Targets\n\n" << summary << "\n\n";
    table(md, target_header, r.targets);
  };
  {
    std::ofstream md(md_path);
    if (!md) throw std::invalid_argument(md_path + ": cannot write");
    md << "# dampsel benchmark report\n\nWritten by `tools/bench.sh` (bench_report); do not edit by hand, run it "
          "again. Medians over the repetitions; the machine is noisy, so compare a figure with the baseline measured "
          "in the same run.\n\n";
    summary_md(md, "##");
    for (const auto& [program, rows] : r.programs) {
      md << "\n## " << program << "\n\n";
      table(md, result_header, rows);
    }
    if (!md) throw std::runtime_error(md_path + ": write failed");
  }
  dampsel::WriteOutputFile(html_path, html_path, [&](std::ostream& out) {
    dampsel::report::HtmlPage page("dampsel benchmark report");
    page.Paragraph(
        "Written by tools/bench.sh (bench_report). Medians over the repetitions; compare a figure with the baseline "
        "measured in the same run.");
    page.Heading("Machine");
    for (const auto& line : r.machine) page.Paragraph(line);
    page.Heading("Targets").Paragraph(summary).Table(target_header, r.targets);
    for (const auto& [program, rows] : r.programs) page.Heading(program).Table(result_header, rows);
    page.Write(out);
  });
  if (!readme_path.empty()) {
    std::ifstream in(readme_path);
    if (!in) throw std::invalid_argument(readme_path + ": cannot open");
    std::stringstream text;
    text << in.rdbuf();
    const std::string all = text.str(), begin = "<!-- bench_report:begin -->\n", end = "<!-- bench_report:end -->";
    const auto b = all.find(begin), e = all.find(end);
    if (b == std::string::npos || e == std::string::npos || e < b)
      throw std::invalid_argument(readme_path + ": no '" + begin.substr(0, begin.size() - 1) + "' … '" + end +
                                  "' section to regenerate");
    std::ostringstream part;
    part << "Generated by `tools/bench.sh` from the run in [REPORT.md](REPORT.md); do not edit by hand.\n\n";
    summary_md(part, "###");
    std::ofstream out(readme_path);
    out << all.substr(0, b + begin.size()) << part.str() << '\n' << all.substr(e);
    if (!out) throw std::runtime_error(readme_path + ": write failed");
  }
  std::cout << md_path << ", " << html_path << ": " << summary << '\n';
  return 0;
} catch (const std::exception& e) {
  std::cerr << "bench_report: " << e.what() << '\n';
  return 2;
}

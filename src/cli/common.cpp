#include "cli/common.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

namespace dampsel::cli {

std::map<std::string, double> ParseAssignments(const std::string& text, const std::string& option) {
  std::map<std::string, double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    const std::string name = eq == std::string::npos ? std::string() : Trim(item.substr(0, eq));
    const auto v = eq == std::string::npos ? std::nullopt : ParseDouble(Trim(item.substr(eq + 1)));
    if (name.empty() || !v)
      throw std::invalid_argument(option + ": expected NAME=number[,NAME=number…], got '" + item + "'");
    if (!out.emplace(name, *v).second) throw std::invalid_argument(option + ": " + name + " is given twice");
  }
  if (out.empty()) throw std::invalid_argument(option + ": expected NAME=number[,NAME=number…]");
  return out;
}

namespace {

// Each Range's bounds, its rule as a message says it, and what --help shows
// after the type (FLOAT:POSITIVE); in the order of the enum.
struct RangeRule {
  double low, high;
  bool low_open, high_open;
  const char* rule;
  const char* help;
};
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr RangeRule kRangeRules[] = {{-kInf, kInf, false, false, "", "FINITE"},
                                     {0.0, kInf, true, false, "> 0", "POSITIVE"},
                                     {0.0, kInf, false, false, ">= 0", "NONNEGATIVE"},
                                     {0.0, 1.0, false, false, "in [0, 1]", "[0,1]"},
                                     {0.0, 1.0, true, true, "in (0, 1)", "(0,1)"},
                                     {1.0, kInf, false, false, ">= 1", ">=1"},
                                     {0.0, 0.5, true, true, "in (0, 0.5)", "(0,0.5)"},
                                     {0.0, 1.0, true, false,
                                      "in (0, 1] m: a suspension's travel from static to a limit, in metres (80 mm is "
                                      "0.08)",
                                      "(0,1]"}};
static_assert(std::size(kRangeRules) == static_cast<std::size_t>(Range::kTravel) + 1, "a rule for each Range");

}  // namespace

void RefuseGiven(std::initializer_list<std::pair<const char*, double>> options, const std::string& why) {
  for (const auto& [flag, value] : options) {
    if (!std::isnan(value)) throw std::invalid_argument(std::string(flag) + " applies to " + why);
  }
}

CLI::Option* Finite(CLI::Option* opt, Range range) {
  const RangeRule& r = kRangeRules[static_cast<int>(range)];
  return opt->check(CLI::Validator(
      [r](std::string& in) -> std::string {
        std::istringstream is(in);
        double v = 0.0;
        is >> v;
        if (is.fail() || !is.eof()) return "'" + in + "' is not a number";
        if (!std::isfinite(v)) return "'" + in + "' is not finite";
        const bool inside = (r.low_open ? v > r.low : v >= r.low) && (r.high_open ? v < r.high : v <= r.high);
        return inside ? std::string() : "'" + in + "' must be " + r.rule;
      },
      r.help));
}

CLI::Option* NotNegative(CLI::Option* opt) {
  return opt->check(CLI::Validator(
      [](std::string& in) -> std::string {
        return Trim(in).rfind('-', 0) == 0 ? "'" + in + "' is negative; give a whole number >= 0" : std::string();
      },
      "UINT"));
}

std::optional<int64_t> IdOf(const std::string& text) {
  const std::optional<int64_t> id = ParseDigits(Trim(text));
  return id && *id >= 1 ? id : std::nullopt;
}

std::string NotAnId(const std::string& text, const std::string& what) {
  return "'" + text + "' is not the id of a " + what + ": ids are whole numbers >= 1";
}

CLI::Option* Id(CLI::Option* opt, const std::string& what) {
  return opt->transform(CLI::Validator(  // a transform: it may rewrite the text
      [what](std::string& in) -> std::string {
        const std::optional<int64_t> id = IdOf(in);
        if (!id) return NotAnId(in, what);
        in = std::to_string(*id);  // without leading zeros, which CLI11 would read as octal ("010" as 8)
        return {};
      },
      "ID"));
}

namespace {

// "" when `digits` ([+-]digits) fits T, else what it is beyond.
template <class T>
std::string FitsOrBeyond(const std::string& in, std::string_view digits) {
  if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
  T v{};
  const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (res.ec != std::errc::result_out_of_range) return {};
  const bool low = !digits.empty() && digits[0] == '-';
  return "'" + in + "' is beyond the whole numbers it takes (at " + (low ? "least " : "most ") +
         std::to_string(low ? std::numeric_limits<T>::min() : std::numeric_limits<T>::max()) + ")";
}

}  // namespace

void DecimalIntegers(CLI::App* app) {
  for (CLI::Option* opt : app->get_options()) {
    const std::string type = opt->get_type_name();
    const bool is_unsigned = type.rfind("UINT", 0) == 0;
    // An id is read and checked by Id(); every other signed one is an int.
    if ((!is_unsigned && type.rfind("INT", 0) != 0) || type.find(":ID") != std::string::npos) continue;
    opt->transform(CLI::Validator(
        [is_unsigned](std::string& in) -> std::string {
          const std::size_t sign = in.rfind('-', 0) == 0 || in.rfind('+', 0) == 0 ? 1 : 0;
          const std::size_t first = in.find_first_not_of('0', sign);
          if (first > sign && first != std::string::npos &&
              in.find_first_not_of("0123456789", first) == std::string::npos)
            in.erase(sign, first - sign);
          // CLI11 said "Could not convert: --top = 3.5", and took a seed past 2^64 − 1 as 2^64 − 1.
          // (A hexadecimal 0x… it reads is left to it.)
          const std::string t = Trim(in);
          if (t.rfind("0x", 0) == 0 || t.rfind("0X", 0) == 0) return {};
          const std::size_t digits = t.rfind('-', 0) == 0 || t.rfind('+', 0) == 0 ? 1 : 0;
          if (t.size() == digits || t.find_first_not_of("0123456789", digits) != std::string::npos)
            return "'" + in + "' is not a whole number";
          return is_unsigned ? FitsOrBeyond<uint64_t>(in, t) : FitsOrBeyond<int>(in, t);
        },
        ""));
  }
  for (CLI::App* sub : app->get_subcommands([](const CLI::App*) { return true; })) DecimalIntegers(sub);
}

CLI::Option* WritableFile(CLI::Option* opt) {
  return opt->check(CLI::Validator(
      [](std::string& in) -> std::string {
        namespace fs = std::filesystem;
        // Not standard output, as many tools read it: it would be a file named "-".
        if (in == "-") return "'-' is not standard output here: it would write a file named '-'; give a file name";
        if (fs::is_directory(in)) return "'" + in + "' is a directory; give a file name";
        const fs::path parent = fs::path(in).parent_path();
        if (!parent.empty() && !fs::is_directory(parent))
          return "cannot write '" + in + "': its directory '" + parent.string() + "' does not exist";
        return {};
      },
      "FILE"));
}

namespace {

// The line of each key a TOML text assigns, by its full name ("table.key",
// or "key" at the top level), for messages: CLI11's items carry no line.
// Checked on the way, with file:line, as CLI11 does not:
// - a table header, outside multi-line arrays: "[name]" or "[a.b]" with
//   letters, digits, '_' and '-', and an optional trailing comment. CLI11
//   takes "[rank" for a key and "[rank]]" for a table "rank]", so its
//   message would name the wrong thing at line 0. Arrays of tables
//   ([[name]]) are not job syntax.
// - a key given twice, which TOML forbids and CLI11 would merge into one key
//   with two values (or, one at the top level and one in a table of
//   `same_as_top`, take as two keys of which the first wins).
std::map<std::string, int> KeyLines(const std::string& path, const std::string& file_text, const std::string& what,
                                    const std::vector<std::string>& same_as_top) {
  struct First {
    int line;
    std::string table;
  };
  std::map<std::string, int> lines;
  std::map<std::string, First> first;  // by the key's meaning: a table of same_as_top is the top level
  std::istringstream in(file_text);
  std::string line, table;
  int open_brackets = 0;  // of a multi-line array value
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string text = Trim(line.substr(0, line.find('#')));
    if (open_brackets == 0 && !text.empty() && text.front() == '[') {
      const auto close = text.find(']');
      const std::string name = close == std::string::npos ? "" : Trim(text.substr(1, close - 1));
      const bool valid_name = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.';
      });
      if (!valid_name || close + 1 != text.size())
        throw std::invalid_argument(path + ":" + std::to_string(n) + ": malformed table header " + QuoteCell(text) +
                                    " in the " + what + " (expected [name])");
      table = name;
      continue;
    }
    const auto equals = text.find('=');
    if (open_brackets == 0 && equals != std::string::npos && equals > 0) {
      const std::string key = Trim(text.substr(0, equals));
      lines.emplace(table.empty() ? key : table + "." + key, n);
      const bool top = table.empty() || std::find(same_as_top.begin(), same_as_top.end(), table) != same_as_top.end();
      const auto [it, inserted] = first.emplace(top ? key : table + "." + key, First{n, table});
      if (!inserted) {
        const std::string& t = it->second.table;
        throw std::invalid_argument(path + ":" + std::to_string(n) + ": " + key + " is given again (first at line " +
                                    std::to_string(it->second.line) +
                                    (t.empty() ? (table.empty() ? "" : ", at the top level") : ", in [" + t + "]") +
                                    "); give each key once");
      }
    }
    bool quoted = false;
    for (char c : text) {  // bracket depth outside strings, for multi-line arrays
      if (c == '"' || c == '\'') quoted = !quoted;
      if (!quoted && c == '[') ++open_brackets;
      if (!quoted && c == ']') open_brackets = std::max(0, open_brackets - 1);
    }
  }
  return lines;
}

}  // namespace

void ForEachConfigKey(const std::string& path, const std::string& what, const std::vector<std::string>& tables,
                      const std::vector<std::string>& same_as_top,
                      const std::function<void(const CLI::ConfigItem&, const std::string&)>& fn) {
  // The file once, checked as text and without a byte-order mark (which
  // CLI11 would read as part of the first key).
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(what + " " + path + ": cannot open it");
  std::string text, line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 1) line = WithoutBom(line);
    RequireTextLine(path, n, line);
    text += line + '\n';
  }
  const std::map<std::string, int> key_lines = KeyLines(path, text, what, same_as_top);
  std::vector<CLI::ConfigItem> items;
  try {
    std::istringstream toml(text);
    items = CLI::ConfigTOML().from_config(toml);
  } catch (const CLI::Error& e) {
    throw std::invalid_argument(what + " " + path + ": " + e.what());
  }
  for (const CLI::ConfigItem& item : items) {
    if (item.name == "++" || item.name == "--") continue;  // section markers
    const auto line_of = key_lines.find(item.fullname());
    const std::string where = path + ":" + std::to_string(line_of == key_lines.end() ? 0 : line_of->second);
    const bool known = item.parents.empty() || (item.parents.size() == 1 && std::find(tables.begin(), tables.end(),
                                                                                      item.parents[0]) != tables.end());
    if (!known) {
      std::string expected;
      for (const auto& t : tables) expected += "[" + t + "], ";
      throw std::invalid_argument(where + ": unknown table '" + item.fullname() + "' (expected " + expected +
                                  "or none)");
    }
    fn(item, where);
  }
}

void ApplyJobFile(CLI::App* app, const std::string& path, const std::string& table) {
  std::vector<std::pair<const CLI::Option*, std::string>> set_at;  // the keys the file set, and where, in its order
  ForEachConfigKey(path, "job file", {table}, {table}, [&](const CLI::ConfigItem& item, const std::string& where) {
    CLI::Option* opt = nullptr;
    try {
      opt = app->get_option("--" + item.name);
    } catch (const CLI::OptionNotFound&) {
      throw std::invalid_argument(where + ": unknown key '" + item.name + "' (not an option of " + app->get_name() +
                                  ")");
    }
    if (opt->count() > 0) return;  // the command line wins
    const bool empty = item.inputs.empty() || std::all_of(item.inputs.begin(), item.inputs.end(),
                                                          [](const std::string& v) { return Trim(v).empty(); });
    if (empty) throw std::invalid_argument(where + ": " + item.name + " has no value");
    if (item.inputs.size() > 1 && opt->get_items_expected_max() <= 1) {
      throw std::invalid_argument(where + ": " + item.name + " takes one value; the file gives a list of " +
                                  std::to_string(item.inputs.size()));
    }
    try {
      for (const std::string& v : item.inputs) opt->add_result(v);
      opt->run_callback();
    } catch (const CLI::Error& e) {
      // A validator names its flag ("--travel: '-1' must be …"); here the key is named already.
      std::string what = e.what();
      if (const std::string flag = "--" + item.name + ": "; what.rfind(flag, 0) == 0) what.erase(0, flag.size());
      throw std::invalid_argument(where + ": " + item.name + ": " + what);
    }
    set_at.emplace_back(opt, where);
  });
  // What CLI11 checks on the command line, checked for the file's keys too
  // (`force-limit = 100` without verify changed nothing).
  for (const auto& [opt, where] : set_at) {
    for (const CLI::Option* needed : opt->get_needs()) {
      if (needed->count() == 0) {
        throw std::invalid_argument(where + ": " + opt->get_name(false, true).substr(2) + " requires " +
                                    needed->get_name(false, true).substr(2) + " (in the file, or " +
                                    needed->get_name(false, true) + ")");
      }
    }
  }
}

}  // namespace dampsel::cli

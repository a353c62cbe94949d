#include "report/list_output.h"

#include "common/text.h"
#include "report/table.h"

namespace dampsel::report {

void to_json(Json& j, const ListOutput& l) {
  Json list = Json::array();
  for (const auto& r : l.dampers) {
    list.push_back({{"id", r.id.value},
                    {"make", r.info.make},
                    {"model", r.info.model},
                    {"valving", r.info.valving},
                    {"adjustable", r.info.adjustable},
                    {"kind", r.info.kind},
                    {"settings", r.settings},
                    {"points", r.points},
                    {"source_repository", r.info.source_repository},
                    {"source_commit", r.info.source_commit},
                    {"source_path", r.info.source_path},
                    {"licence", r.info.licence}});
  }
  j = {{"dampers", list}};
}

void from_json(const Json& j, ListOutput& l) {
  l.dampers.clear();
  for (const Json& x : j.at("dampers")) {
    catalogue::DamperRow r;
    r.id.value = x.at("id").get<int64_t>();
    r.info.make = x.at("make").get<std::string>();
    r.info.model = x.at("model").get<std::string>();
    r.info.valving = x.at("valving").get<std::string>();
    r.info.adjustable = x.at("adjustable").get<bool>();
    r.info.kind = x.at("kind").get<std::string>();
    r.settings = x.at("settings").get<int>();
    r.points = x.at("points").get<int>();
    r.info.source_repository = x.at("source_repository").get<std::string>();
    r.info.source_commit = x.at("source_commit").get<std::string>();
    r.info.source_path = x.at("source_path").get<std::string>();
    r.info.licence = x.at("licence").get<std::string>();
    l.dampers.push_back(std::move(r));
  }
}

void WriteCsv(const ListOutput& l, std::ostream& out) {
  out << "id,make,model,valving,adjustable,kind,settings,points,source_repository,source_commit,source_path,licence\n";
  for (const auto& r : l.dampers) {
    out << r.id.value << ',' << CsvField(r.info.make) << ',' << CsvField(r.info.model) << ','
        << CsvField(r.info.valving) << ',' << (r.info.adjustable ? 1 : 0) << ',' << r.info.kind << ',' << r.settings
        << ',' << r.points << ',' << CsvField(r.info.source_repository) << ',' << r.info.source_commit << ','
        << CsvField(r.info.source_path) << ',' << CsvField(r.info.licence) << '\n';
  }
}

void WriteText(const ListOutput& l, const TextOptions& text, std::ostream& out) {
  // 120 columns: the damper's names in one column, the source (the
  // repository of a shipped damper, the file a user's import read first)
  // and the licence's first clause ("BSD-3-Clause", "none stated")
  // shortened; --wide and --json give them whole.
  std::vector<std::vector<std::string>> table;
  table.reserve(l.dampers.size());
  const auto cut = [&](const std::string& s, std::size_t width, bool middle = false) {
    return text.wide ? s : Truncate(s, width, middle);
  };
  for (const auto& r : l.dampers) {
    const std::string licence = r.info.licence.empty() ? "not recorded" : r.info.licence;
    table.push_back({std::to_string(r.id.value), cut(r.info.DisplayName(), 36), r.info.adjustable ? "yes" : "no",
                     catalogue::ShortKind(r.info.kind), std::to_string(r.settings), std::to_string(r.points),
                     cut(r.info.source_repository.empty() ? r.info.source_path : r.info.source_repository, 24, true),
                     text.wide ? licence : Truncate(Trim(licence.substr(0, licence.find_first_of(";("))), 12)});
  }
  PrintTable(out, {"id", "damper", "adj.", "kind", "settings", "points", "source", "licence"}, table);
}

}  // namespace dampsel::report

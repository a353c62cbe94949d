// A minimal streaming JSON writer for the CLI's --json outputs. Non-finite
// numbers are written as null, never as NaN.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace dampsel::report {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& os) : os_(os) {}
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view key);
  JsonWriter& Value(double v);
  JsonWriter& Value(int v);
  JsonWriter& Value(bool v);
  JsonWriter& Value(std::string_view v);
  JsonWriter& Value(const char* v) { return Value(std::string_view(v)); }
  /// [a, b] as a two-element array.
  JsonWriter& Pair(double a, double b);

 private:
  void Separator();
  void WriteString(std::string_view v);
  std::ostream& os_;
  std::vector<bool> first_{true};  // per nesting level: no element written yet
  bool after_key_ = false;
};

/// Shortest round-trip decimal form of v ("null" when not finite).
std::string FormatNumber(double v);

}  // namespace dampsel::report

#include "report/json.h"

#include <charconv>
#include <cmath>

namespace dampsel::report {

std::string FormatNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void JsonWriter::Separator() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.back()) os_ << ',';
  first_.back() = false;
}

JsonWriter& JsonWriter::BeginObject() {
  Separator();
  os_ << '{';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::EndObject() {
  first_.pop_back();
  os_ << '}';
  return *this;
}
JsonWriter& JsonWriter::BeginArray() {
  Separator();
  os_ << '[';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::EndArray() {
  first_.pop_back();
  os_ << ']';
  return *this;
}
JsonWriter& JsonWriter::Key(std::string_view key) {
  Separator();
  WriteString(key);
  os_ << ':';
  after_key_ = true;
  return *this;
}
JsonWriter& JsonWriter::Value(double v) {
  Separator();
  os_ << FormatNumber(v);
  return *this;
}
JsonWriter& JsonWriter::Value(int v) {
  Separator();
  os_ << v;
  return *this;
}
JsonWriter& JsonWriter::Value(bool v) {
  Separator();
  os_ << (v ? "true" : "false");
  return *this;
}
JsonWriter& JsonWriter::Value(std::string_view v) {
  Separator();
  WriteString(v);
  return *this;
}

void JsonWriter::WriteString(std::string_view v) {
  os_ << '"';
  for (char c : v) {
    switch (c) {
      case '"': os_ << "\\\""; break;
      case '\\': os_ << "\\\\"; break;
      case '\n': os_ << "\\n"; break;
      case '\t': os_ << "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static const char* hex = "0123456789abcdef";
          os_ << "\\u00" << hex[(c >> 4) & 0xF] << hex[c & 0xF];
        } else {
          os_ << c;
        }
    }
  }
  os_ << '"';
}

JsonWriter& JsonWriter::Pair(double a, double b) {
  BeginArray();
  Value(a);
  Value(b);
  return EndArray();
}

}  // namespace dampsel::report

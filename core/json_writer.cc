#include "core/json_writer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace platebif {

std::string JsonQuote(const std::string& text) {
  std::string quoted = "\"";
  for (const char character : text) {
    switch (character) {
      case '"': quoted += "\\\""; break;
      case '\\': quoted += "\\\\"; break;
      case '\n': quoted += "\\n"; break;
      case '\t': quoted += "\\t"; break;
      case '\r': quoted += "\\r"; break;
      default:
        if (static_cast<unsigned char>(character) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof(escape), "\\u%04x", character);
          quoted += escape;
        } else {
          quoted += character;
        }
    }
  }
  return quoted + "\"";
}

void JsonWriter::Indent() {
  *out_ << '\n' << std::string(2 * levels_.size(), ' ');
}

void JsonWriter::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (levels_.empty()) return;
  if (levels_.back().is_object) throw std::logic_error("JsonWriter: a value inside an object needs a Key first");
  if (!levels_.back().empty) *out_ << ',';
  levels_.back().empty = false;
  Indent();
}

void JsonWriter::Key(const std::string& key) {
  if (levels_.empty() || !levels_.back().is_object || after_key_) {
    throw std::logic_error("JsonWriter: Key '" + key + "' outside an object or after another key");
  }
  if (!levels_.back().empty) *out_ << ',';
  levels_.back().empty = false;
  Indent();
  *out_ << JsonQuote(key) << ": ";
  after_key_ = true;
}

void JsonWriter::BeginObject() {
  BeforeValue();
  *out_ << '{';
  levels_.push_back({true, true});
}

void JsonWriter::BeginArray() {
  BeforeValue();
  *out_ << '[';
  levels_.push_back({false, true});
}

void JsonWriter::EndObject() {
  if (levels_.empty() || !levels_.back().is_object || after_key_) {
    throw std::logic_error("JsonWriter: EndObject without a matching BeginObject");
  }
  const bool empty = levels_.back().empty;
  levels_.pop_back();
  if (!empty) Indent();
  *out_ << '}';
  if (levels_.empty()) *out_ << '\n';
}

void JsonWriter::EndArray() {
  if (levels_.empty() || levels_.back().is_object) {
    throw std::logic_error("JsonWriter: EndArray without a matching BeginArray");
  }
  const bool empty = levels_.back().empty;
  levels_.pop_back();
  if (!empty) Indent();
  *out_ << ']';
  if (levels_.empty()) *out_ << '\n';
}

void JsonWriter::String(const std::string& value) {
  BeforeValue();
  *out_ << JsonQuote(value);
}

void JsonWriter::Number(double value) {
  BeforeValue();
  if (!std::isfinite(value)) {
    *out_ << "null";
    return;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  *out_ << buffer;
}

void JsonWriter::Number(std::optional<double> value) {
  if (value) {
    Number(*value);
  } else {
    Null();
  }
}

void JsonWriter::Integer(long long value) {
  BeforeValue();
  *out_ << value;
}

void JsonWriter::Bool(bool value) {
  BeforeValue();
  *out_ << (value ? "true" : "false");
}

void JsonWriter::Null() {
  BeforeValue();
  *out_ << "null";
}

}  // namespace platebif

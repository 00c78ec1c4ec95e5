#include "io/json_reader.h"

#include "io/json_writer.h"

#include <cctype>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace platebif {

const JsonValue* JsonValue::Find(const std::string& key) const {
  const JsonValue* found = nullptr;
  for (const auto& member : members_) {
    if (member.first == key) found = &member.second;
  }
  return found;
}

JsonValue JsonValue::Bool(bool value) {
  JsonValue json;
  json.kind_ = Kind::kBool;
  json.bool_ = value;
  return json;
}

JsonValue JsonValue::Number(double value) {
  JsonValue json;
  json.kind_ = Kind::kNumber;
  json.number_ = value;
  return json;
}

JsonValue JsonValue::String(std::string value) {
  JsonValue json;
  json.kind_ = Kind::kString;
  json.string_ = std::move(value);
  return json;
}

JsonValue JsonValue::Array(std::vector<JsonValue> elements) {
  JsonValue json;
  json.kind_ = Kind::kArray;
  json.elements_ = std::move(elements);
  return json;
}

JsonValue JsonValue::Object(std::vector<std::pair<std::string, JsonValue>> members) {
  JsonValue json;
  json.kind_ = Kind::kObject;
  json.members_ = std::move(members);
  return json;
}

namespace {

constexpr int kMaxDepth = 256;

// "line L, column C" of the byte at 0-based `offset`.
std::string Position(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// The offset of the first bracket nested deeper than kMaxDepth levels below
// the document's value, or npos. Checked before parsing so a hostile file
// cannot make the conversion below (recursive) run out of stack.
std::size_t TooDeep(const std::string& text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth + 1) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string::npos;
}

// Builds JsonValues from nlohmann-json's SAX events, keeping every member of
// an object in document order (repeated keys included, as Find documents).
class Builder : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit Builder(const std::string& text) : text_(text) {}

  bool null() override { return Add(JsonValue()); }
  bool boolean(bool value) override { return Add(JsonValue::Bool(value)); }
  bool number_integer(number_integer_t value) override { return Add(JsonValue::Number(double(value))); }
  bool number_unsigned(number_unsigned_t value) override { return Add(JsonValue::Number(double(value))); }
  bool number_float(number_float_t value, const string_t&) override { return Add(JsonValue::Number(value)); }
  bool string(string_t& value) override { return Add(JsonValue::String(value)); }
  bool binary(binary_t&) override { return false; }  // not produced by the text parser
  bool start_object(std::size_t) override { return Open(true); }
  bool key(string_t& value) override {
    open_.back().keys.push_back(value);
    return true;
  }
  bool end_object() override { return Close(); }
  bool start_array(std::size_t) override { return Open(false); }
  bool end_array() override { return Close(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& error) override {
    // nlohmann-json's message reads "[json.exception.parse_error.101] parse
    // error at line L, column C: what went wrong; last read: '...'". Its
    // position lies past the look-ahead character that ended a token, so the
    // line and column are recounted here at the offending token; the echo of
    // the token, which in a hostile file can be any length, is left out.
    std::string message = error.what();
    message = message.substr(0, message.find("; last read: "));
    const std::size_t at = message.find(": ", message.find(" at line "));
    error_ =
        Position(text_, ErrorOffset(position)) + ": " + (at != std::string::npos ? message.substr(at + 2) : message);
    return false;
  }

  JsonValue TakeResult() { return std::move(result_); }
  const std::string& error() const { return error_; }

 private:
  struct Container {
    bool is_object = false;
    std::vector<std::string> keys;
    std::vector<JsonValue> values;
  };

  bool Add(JsonValue value) {
    if (open_.empty()) {
      result_ = std::move(value);
    } else {
      open_.back().values.push_back(std::move(value));
    }
    return true;
  }
  bool Open(bool is_object) {
    open_.push_back({is_object, {}, {}});
    return true;
  }
  bool Close() {
    Container closed = std::move(open_.back());
    open_.pop_back();
    if (!closed.is_object) return Add(JsonValue::Array(std::move(closed.values)));
    std::vector<std::pair<std::string, JsonValue>> members;
    members.reserve(closed.values.size());
    for (std::size_t i = 0; i < closed.values.size(); ++i) {
      members.emplace_back(std::move(closed.keys[i]), std::move(closed.values[i]));
    }
    return Add(JsonValue::Object(std::move(members)));
  }

  // The 0-based offset of the character an error points at, from
  // nlohmann-json's count of characters read (`read`): the last one read, or
  // the token before white space read ahead of the next one.
  std::size_t ErrorOffset(std::size_t read) const {
    std::size_t offset = read > 0 ? read - 1 : 0;
    if (offset >= text_.size()) return text_.size();
    while (offset > 0 && std::isspace(static_cast<unsigned char>(text_[offset]))) --offset;
    return offset;
  }

  const std::string& text_;
  std::vector<Container> open_;
  JsonValue result_;
  std::string error_;
};

}  // namespace

std::string SchemaProblem(const JsonValue& document) {
  const JsonValue* schema = document.Find("schema");
  if (schema == nullptr) return "";
  if (schema->IsString() && (schema->AsString() == kJsonSchema || schema->AsString() == kPreviousJsonSchema)) return "";
  // A hostile value is not echoed: only its kind, or a short printable prefix.
  std::string shown = schema->IsString() ? schema->AsString().substr(0, 40) : "(not a string)";
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return std::string("schema '") + shown + "' is not " + kJsonSchema + " or " + kPreviousJsonSchema +
         ", the layouts this platebif reads (a file without \"schema\" is read as platebif/2)";
}

bool ParseJson(const std::string& text, JsonValue* value, std::string* error) {
  const std::size_t deep = TooDeep(text);
  if (deep != std::string::npos) {
    if (error) *error = Position(text, deep) + ": expected at most " + std::to_string(kMaxDepth) + " nested levels";
    return false;
  }
  Builder builder(text);
  if (!nlohmann::json::sax_parse(text, &builder)) {
    if (error) *error = builder.error();
    return false;
  }
  *value = builder.TakeResult();
  return true;
}

}  // namespace platebif

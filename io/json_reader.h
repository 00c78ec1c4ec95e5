#ifndef PLATEBIF_IO_JSON_READER_H_
#define PLATEBIF_IO_JSON_READER_H_

#include <string>
#include <utility>
#include <vector>

namespace platebif {

// One parsed JSON value (RFC 8259, parsed by nlohmann-json), the reading counterpart of JsonWriter
// (io/json_writer.h): enough to read our own summary files back. Objects
// keep their keys in document order; a number is a double (JsonWriter's
// shortest round-trip numbers read back exactly).
class JsonValue {
 public:
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };

  JsonValue() = default;  // null

  Kind kind() const { return kind_; }
  bool IsNull() const { return kind_ == Kind::kNull; }
  bool IsBool() const { return kind_ == Kind::kBool; }
  bool IsNumber() const { return kind_ == Kind::kNumber; }
  bool IsString() const { return kind_ == Kind::kString; }
  bool IsArray() const { return kind_ == Kind::kArray; }
  bool IsObject() const { return kind_ == Kind::kObject; }

  // The value of a bool / number / string; `fallback` for any other kind.
  bool AsBool(bool fallback = false) const { return kind_ == Kind::kBool ? bool_ : fallback; }
  double AsNumber(double fallback) const { return kind_ == Kind::kNumber ? number_ : fallback; }
  const std::string& AsString() const { return string_; }  // empty unless a string

  // Elements of an array (empty otherwise).
  const std::vector<JsonValue>& Elements() const { return elements_; }
  // Members of an object in document order (empty otherwise).
  const std::vector<std::pair<std::string, JsonValue>>& Members() const { return members_; }
  // The member named `key` of an object, or nullptr (also for a non-object).
  // With repeated keys, the last one wins (as in most readers).
  const JsonValue* Find(const std::string& key) const;

  static JsonValue Bool(bool value);
  static JsonValue Number(double value);
  static JsonValue String(std::string value);
  static JsonValue Array(std::vector<JsonValue> elements);
  static JsonValue Object(std::vector<std::pair<std::string, JsonValue>> members);

 private:
  Kind kind_ = Kind::kNull;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<JsonValue> elements_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

// Parses one JSON document (surrounding white space allowed). False with
// "line L, column C: what went wrong" in *error for malformed text; *value
// is then unspecified. Nesting deeper than 256 levels is refused.
bool ParseJson(const std::string& text, JsonValue* value, std::string* error);

// Empty when `document` may be read as the layout of kJsonSchema
// (io/json_writer.h): its "schema" is kJsonSchema or kPreviousJsonSchema (whose
// few differences the readers know), or it has none (a file written before the
// schema was versioned, whose fields are those of kPreviousJsonSchema).
// Otherwise what is wrong, to follow the file's name in a message.
std::string SchemaProblem(const JsonValue& document);

}  // namespace platebif

#endif  // PLATEBIF_IO_JSON_READER_H_

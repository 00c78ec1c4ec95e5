#ifndef PLATEBIF_CORE_JSON_WRITER_H_
#define PLATEBIF_CORE_JSON_WRITER_H_

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace platebif {

// Streams one JSON document, indented by two spaces. Numbers carry 17
// significant digits, so every double reads back exactly; a non-finite or
// absent (nullopt) number is written as null, never as NaN. The caller
// nests Begin/End calls correctly and writes a Key before each value inside
// an object; a violation throws std::logic_error.
class JsonWriter {
 public:
  explicit JsonWriter(std::ostream* out) : out_(out) {}

  void BeginObject();
  void EndObject();
  void BeginArray();
  void EndArray();
  void Key(const std::string& key);

  void String(const std::string& value);
  void Number(double value);
  void Number(std::optional<double> value);
  void Integer(long long value);
  void Bool(bool value);
  void Null();

  // Key then value, for the common case.
  template <typename T>
  void Field(const std::string& key, const T& value) {
    Key(key);
    Write(value);
  }

 private:
  struct Level {
    bool is_object = false;
    bool empty = true;
  };
  void Write(const std::string& value) { String(value); }
  void Write(const char* value) { String(value); }
  void Write(double value) { Number(value); }
  void Write(std::optional<double> value) { Number(value); }
  void Write(int value) { Integer(value); }
  void Write(long long value) { Integer(value); }
  void Write(bool value) { Bool(value); }

  // Separator and indentation before a value (or key) at the current level.
  void BeforeValue();
  void Indent();

  std::ostream* out_;
  std::vector<Level> levels_;
  bool after_key_ = false;
};

// The JSON string literal of `text` (quotes and escapes included).
std::string JsonQuote(const std::string& text);

}  // namespace platebif

#endif  // PLATEBIF_CORE_JSON_WRITER_H_

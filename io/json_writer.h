#ifndef PLATEBIF_IO_JSON_WRITER_H_
#define PLATEBIF_IO_JSON_WRITER_H_

#include <memory>
#include <optional>
#include <ostream>
#include <string>

namespace platebif {

// The version of the layout of every JSON file platebif writes, its first
// field "schema" (docs/outputs.md). Version 1 is the unversioned layout that
// came before it; version 2 differs from 3 only in the scene block of trace,
// locus and converge documents (one block for every command since 3) and in
// locus's load_name and physical_load_name (then "load", "physical_load").
inline constexpr char kJsonSchema[] = "platebif/3";
inline constexpr char kPreviousJsonSchema[] = "platebif/2";

// Streams one JSON document through nlohmann-json, indented by two spaces,
// keys in the order written. Numbers are written in the shortest form that
// reads back to the same double, a whole number below 2^53 without a fraction
// ("8", not "8.0"); a non-finite or absent (nullopt) number is
// written as null, never as NaN (docs/outputs.md). The document is written to
// `out` when its outermost object or array ends. The caller nests Begin/End
// calls correctly and writes a Key before each value inside an object; a
// violation throws std::logic_error.
class JsonWriter {
 public:
  explicit JsonWriter(std::ostream* out);
  ~JsonWriter();
  JsonWriter(const JsonWriter&) = delete;
  JsonWriter& operator=(const JsonWriter&) = delete;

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
  struct Document;
  void Write(const std::string& value) { String(value); }
  void Write(const char* value) { String(value); }
  void Write(double value) { Number(value); }
  void Write(std::optional<double> value) { Number(value); }
  void Write(int value) { Integer(value); }
  void Write(long long value) { Integer(value); }
  void Write(bool value) { Bool(value); }

  std::ostream* out_;
  std::unique_ptr<Document> document_;
};

}  // namespace platebif

#endif  // PLATEBIF_IO_JSON_WRITER_H_

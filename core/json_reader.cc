#include "core/json_reader.h"

#include <cstdlib>
#include <cstring>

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

class Parser {
 public:
  explicit Parser(const std::string& text) : text_(text) {}

  bool ParseDocument(JsonValue* value, std::string* error) {
    SkipSpace();
    if (!ParseValue(0, value)) return Fail(error);
    SkipSpace();
    if (at_ != text_.size()) {
      problem_ = "expected the end of the document";
      return Fail(error);
    }
    return true;
  }

 private:
  bool Fail(std::string* error) const {
    if (error) {
      int line = 1, column = 1;
      for (std::size_t i = 0; i < at_ && i < text_.size(); ++i) {
        if (text_[i] == '\n') {
          ++line;
          column = 1;
        } else {
          ++column;
        }
      }
      *error = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + problem_;
    }
    return false;
  }

  bool Expected(const std::string& what) {
    problem_ = "expected " + what;
    return false;
  }

  void SkipSpace() {
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\r' || text_[at_] == '\n')) {
      ++at_;
    }
  }

  bool Literal(const char* word) {
    const std::size_t length = std::strlen(word);
    if (text_.compare(at_, length, word) != 0) return false;
    at_ += length;
    return true;
  }

  bool ParseValue(int depth, JsonValue* value) {
    if (depth > kMaxDepth) return Expected("at most " + std::to_string(kMaxDepth) + " nested levels");
    if (at_ >= text_.size()) return Expected("a value");
    const char c = text_[at_];
    if (c == '{') return ParseObject(depth, value);
    if (c == '[') return ParseArray(depth, value);
    if (c == '"') {
      std::string text;
      if (!ParseString(&text)) return false;
      *value = JsonValue::String(std::move(text));
      return true;
    }
    if (Literal("true")) {
      *value = JsonValue::Bool(true);
      return true;
    }
    if (Literal("false")) {
      *value = JsonValue::Bool(false);
      return true;
    }
    if (Literal("null")) {
      *value = JsonValue();
      return true;
    }
    if (c == '-' || (c >= '0' && c <= '9')) return ParseNumber(value);
    return Expected("a value (object, array, string, number, true, false or null)");
  }

  bool ParseObject(int depth, JsonValue* value) {
    ++at_;  // '{'
    std::vector<std::pair<std::string, JsonValue>> members;
    SkipSpace();
    if (at_ < text_.size() && text_[at_] == '}') {
      ++at_;
      *value = JsonValue::Object(std::move(members));
      return true;
    }
    while (true) {
      SkipSpace();
      if (at_ >= text_.size() || text_[at_] != '"') return Expected("a string key");
      std::string key;
      if (!ParseString(&key)) return false;
      SkipSpace();
      if (at_ >= text_.size() || text_[at_] != ':') return Expected("':' after the key");
      ++at_;
      SkipSpace();
      JsonValue member;
      if (!ParseValue(depth + 1, &member)) return false;
      members.emplace_back(std::move(key), std::move(member));
      SkipSpace();
      if (at_ < text_.size() && text_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < text_.size() && text_[at_] == '}') {
        ++at_;
        *value = JsonValue::Object(std::move(members));
        return true;
      }
      return Expected("',' or '}'");
    }
  }

  bool ParseArray(int depth, JsonValue* value) {
    ++at_;  // '['
    std::vector<JsonValue> elements;
    SkipSpace();
    if (at_ < text_.size() && text_[at_] == ']') {
      ++at_;
      *value = JsonValue::Array(std::move(elements));
      return true;
    }
    while (true) {
      SkipSpace();
      JsonValue element;
      if (!ParseValue(depth + 1, &element)) return false;
      elements.push_back(std::move(element));
      SkipSpace();
      if (at_ < text_.size() && text_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < text_.size() && text_[at_] == ']') {
        ++at_;
        *value = JsonValue::Array(std::move(elements));
        return true;
      }
      return Expected("',' or ']'");
    }
  }

  bool ParseNumber(JsonValue* value) {
    // The JSON grammar, checked before strtod (which also takes hex, inf, ...).
    const std::size_t begin = at_;
    if (text_[at_] == '-') ++at_;
    const auto digits = [&]() {
      const std::size_t first = at_;
      while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') ++at_;
      return at_ > first;
    };
    if (at_ < text_.size() && text_[at_] == '0') {
      ++at_;
    } else if (!digits()) {
      return Expected("a digit");
    }
    if (at_ < text_.size() && text_[at_] == '.') {
      ++at_;
      if (!digits()) return Expected("a digit after '.'");
    }
    if (at_ < text_.size() && (text_[at_] == 'e' || text_[at_] == 'E')) {
      ++at_;
      if (at_ < text_.size() && (text_[at_] == '+' || text_[at_] == '-')) ++at_;
      if (!digits()) return Expected("a digit in the exponent");
    }
    const std::string token = text_.substr(begin, at_ - begin);
    *value = JsonValue::Number(std::strtod(token.c_str(), nullptr));
    return true;
  }

  static void AppendUtf8(unsigned code, std::string* out) {
    if (code < 0x80) {
      *out += static_cast<char>(code);
    } else if (code < 0x800) {
      *out += static_cast<char>(0xC0 | (code >> 6));
      *out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      *out += static_cast<char>(0xE0 | (code >> 12));
      *out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      *out += static_cast<char>(0xF0 | (code >> 18));
      *out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      *out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  bool ParseHex4(unsigned* code) {
    if (at_ + 4 > text_.size()) return Expected("four hex digits after \\u");
    unsigned result = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = text_[at_++];
      result <<= 4;
      if (c >= '0' && c <= '9') {
        result |= static_cast<unsigned>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        result |= static_cast<unsigned>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        result |= static_cast<unsigned>(c - 'A' + 10);
      } else {
        --at_;
        return Expected("four hex digits after \\u");
      }
    }
    *code = result;
    return true;
  }

  bool ParseString(std::string* out) {
    ++at_;  // '"'
    while (true) {
      if (at_ >= text_.size()) return Expected("'\"' to close the string");
      const char c = text_[at_];
      if (c == '"') {
        ++at_;
        return true;
      }
      if (static_cast<unsigned char>(c) < 0x20) return Expected("no control character inside a string");
      if (c != '\\') {
        *out += c;
        ++at_;
        continue;
      }
      ++at_;
      if (at_ >= text_.size()) return Expected("an escape after '\\'");
      const char escape = text_[at_++];
      switch (escape) {
        case '"': *out += '"'; break;
        case '\\': *out += '\\'; break;
        case '/': *out += '/'; break;
        case 'b': *out += '\b'; break;
        case 'f': *out += '\f'; break;
        case 'n': *out += '\n'; break;
        case 'r': *out += '\r'; break;
        case 't': *out += '\t'; break;
        case 'u': {
          unsigned code = 0;
          if (!ParseHex4(&code)) return false;
          if (code >= 0xD800 && code < 0xDC00) {
            // A high surrogate must be followed by \u and a low one.
            unsigned low = 0;
            if (!Literal("\\u") || !ParseHex4(&low) || low < 0xDC00 || low >= 0xE000) {
              return Expected("a low surrogate \\uDC00..\\uDFFF after a high one");
            }
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code < 0xE000) {
            return Expected("a high surrogate before a low one");
          }
          AppendUtf8(code, out);
          break;
        }
        default:
          --at_;
          return Expected("one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u");
      }
    }
  }

  const std::string& text_;
  std::size_t at_ = 0;
  std::string problem_;
};

}  // namespace

bool ParseJson(const std::string& text, JsonValue* value, std::string* error) {
  Parser parser(text);
  return parser.ParseDocument(value, error);
}

}  // namespace platebif

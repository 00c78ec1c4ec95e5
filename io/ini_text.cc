#include "io/ini_text.h"

#include <cstdio>

namespace platebif {
namespace {

std::string_view Trim(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const std::size_t last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::string Hex(unsigned char byte) {
  char buffer[8];
  std::snprintf(buffer, sizeof(buffer), "0x%02x", byte);
  return buffer;
}

// `column` counts the characters before the byte (as an editor shows the line), from 0.
std::string Position(int line, std::size_t column) {
  return "on line " + std::to_string(line) + ", column " + std::to_string(column + 1) + ", counted in characters";
}

// The length of the well-formed UTF-8 sequence starting at text[i], or 0
// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t Utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

// Refuses what is not text, naming the first offending byte and where it is.
bool CheckIsText(std::string_view text, IniError* error) {
  int line = 1;
  std::size_t column = 0;  // characters before text[i] on its line
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      ++i;
      column = 0;
      continue;
    }
    if (c < 0x80) {
      const bool crlf = c == '\r' && i + 1 < text.size() && text[i + 1] == '\n';
      if ((c < 0x20 && c != '\t' && !crlf) || c == 0x7F) {
        error->line = 0;
        error->message = "is not a text file (" + (c == 0 ? std::string("NUL byte") : "control character " + Hex(c)) +
                         " " + Position(line, column) + ")";
        return false;
      }
      ++i;
      ++column;
      continue;
    }
    const std::size_t length = Utf8SequenceLength(text, i);
    if (length == 0) {
      error->line = 0;
      error->message = "is not UTF-8 text (byte " + Hex(c) + " " + Position(line, column) + ")";
      return false;
    }
    i += length;
    ++column;
  }
  return true;
}

}  // namespace

bool ParseIniText(std::string_view text, std::vector<IniEntry>* entries, IniError* error) {
  entries->clear();
  *error = IniError();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  if (!CheckIsText(text, error)) return false;
  std::string section;
  int line = 0;
  for (std::size_t start = 0; start <= text.size();) {
    ++line;
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view content = text.substr(start, end - start);
    start = end + 1;
    if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
    const std::size_t comment = content.find('#');
    if (comment != std::string_view::npos) content = content.substr(0, comment);
    content = Trim(content);
    if (content.empty()) continue;
    error->line = line;
    const std::string quoted = "'" + std::string(content) + "'";
    if (content.front() == '[' && content.back() == ']') {
      const std::string_view name = Trim(content.substr(1, content.size() - 2));
      if (name.empty()) {
        error->message = quoted + " names no section";
        return false;
      }
      if (name.find_first_of("[]=") != std::string_view::npos) {
        error->message = quoted + " is neither a [section] header nor key = value";
        return false;
      }
      section = std::string(name);
      continue;
    }
    const std::size_t equals = content.find('=');
    if (equals == std::string_view::npos) {
      error->message = quoted + " is neither a [section] header nor key = value";
      return false;
    }
    IniEntry entry;
    entry.line = line;
    entry.section = section;
    entry.key = std::string(Trim(content.substr(0, equals)));
    entry.value = std::string(Trim(content.substr(equals + 1)));
    if (entry.key.empty()) {
      error->message = quoted + " has no key before '='";
      return false;
    }
    if (entry.key.find_first_of("[]") != std::string::npos) {
      error->message = quoted + " is neither a [section] header nor key = value";
      return false;
    }
    entries->push_back(std::move(entry));
  }
  *error = IniError();
  return true;
}

}  // namespace platebif

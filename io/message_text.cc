#include "io/message_text.h"

#include <cstdint>
#include <cstdio>

namespace platebif {
namespace {

// The UTF-8 sequence at text[at]: its length and code point, or 0 if invalid
// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
int DecodeUtf8(const std::string& text, std::size_t at, std::uint32_t* code_point) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  int length = 0;
  std::uint32_t value = 0, least = 0;
  if (lead < 0x80) {
    *code_point = lead;
    return 1;
  } else if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2, value = lead & 0x1F, least = 0x80;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3, value = lead & 0x0F, least = 0x800;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4, value = lead & 0x07, least = 0x10000;
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  for (int i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xC0) != 0x80) return 0;
    value = (value << 6) | (byte(at + i) & 0x3F);
  }
  if (value < least || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return 0;
  *code_point = value;
  return length;
}

// The name of a character a reader cannot see, or nullptr for a visible one.
const char* InvisibleName(std::uint32_t c) {
  switch (c) {
    case '\t': return "tab";
    case '\n': return "line feed";
    case '\r': return "carriage return";
    case 0x00: return "null";
    case 0x7F: return "delete";
    case 0xA0: return "no-break space";
    case 0xAD: return "soft hyphen";
    case 0x034F: return "combining grapheme joiner";
    case 0x061C: return "arabic letter mark";
    case 0x115F:
    case 0x1160:
    case 0x3164:
    case 0xFFA0: return "hangul filler";
    case 0x1680: return "ogham space mark";
    case 0x180E: return "mongolian vowel separator";
    case 0x2000: return "en quad";
    case 0x2001: return "em quad";
    case 0x2002: return "en space";
    case 0x2003: return "em space";
    case 0x2004: return "three-per-em space";
    case 0x2005: return "four-per-em space";
    case 0x2006: return "six-per-em space";
    case 0x2007: return "figure space";
    case 0x2008: return "punctuation space";
    case 0x2009: return "thin space";
    case 0x200A: return "hair space";
    case 0x200B: return "zero width space";
    case 0x200C: return "zero width non-joiner";
    case 0x200D: return "zero width joiner";
    case 0x200E: return "left-to-right mark";
    case 0x200F: return "right-to-left mark";
    case 0x2028: return "line separator";
    case 0x2029: return "paragraph separator";
    case 0x202F: return "narrow no-break space";
    case 0x205F: return "medium mathematical space";
    case 0x2060: return "word joiner";
    case 0x3000: return "ideographic space";
    case 0xFEFF: return "byte order mark";
    default: break;
  }
  if (c < 0x20 || (c >= 0x80 && c < 0xA0)) return "control character";
  // Bidirectional embeddings and isolates (U+202A..U+202E, U+2066..U+2069),
  // invisible operators (U+2061..U+2064), other format characters
  // (U+206A..U+206F) and the interlinear annotation marks (U+FFF9..U+FFFB).
  if ((c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069)) return "bidirectional control";
  if ((c >= 0x2061 && c <= 0x2064) || (c >= 0x206A && c <= 0x206F) || (c >= 0xFFF9 && c <= 0xFFFB)) {
    return "invisible format character";
  }
  return nullptr;
}

std::string Named(std::uint32_t c, const char* name) {
  char text[64];
  std::snprintf(text, sizeof(text), "<U+%04X %s>", static_cast<unsigned>(c), name);
  return text;
}

// Cuts every run of more than kLongestShownRun bytes without a space.
std::string CutLongRuns(const std::string& text) {
  std::string cut;
  std::size_t run_start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != ' ') continue;
    std::size_t length = i - run_start;
    if (length > kLongestShownRun) {
      // The quotes and punctuation around the run belong to the message
      // ("'KEY'", "VALUE: must be ..."), not to the value it counts.
      const bool opened = std::string("'(").find(text[run_start]) != std::string::npos;
      const bool closed = std::string(":;,)'").find(text[i - 1]) != std::string::npos;
      if (opened) {
        cut += text[run_start++];
        --length;
      }
      if (closed) --length;
      std::size_t shown = kShownPrefix - (opened ? 1 : 0);
      while (shown > 0 && (static_cast<unsigned char>(text[run_start + shown]) & 0xC0) == 0x80) --shown;
      cut += text.substr(run_start, shown) + "...(" + std::to_string(length) + " bytes)";
      if (closed) cut += text[i - 1];
    } else {
      cut += text.substr(run_start, length);
    }
    if (i < text.size()) cut += ' ';
    run_start = i + 1;
  }
  return cut;
}

}  // namespace

std::string ReadableMessage(const std::string& text) {
  std::string named;
  for (std::size_t at = 0; at < text.size();) {
    std::uint32_t c = 0;
    const int length = DecodeUtf8(text, at, &c);
    if (length == 0) {
      char byte[16];
      std::snprintf(byte, sizeof(byte), "<0x%02X>", static_cast<unsigned char>(text[at]));
      named += byte;
      ++at;
      continue;
    }
    const char* name = InvisibleName(c);
    named += name != nullptr ? Named(c, name) : text.substr(at, length);
    at += length;
  }
  return CutLongRuns(named);
}

std::size_t InvisibleCharacterColumn(const std::string& line, const std::string& message) {
  std::size_t at = 0;
  for (std::size_t column = 1; at < line.size(); ++column) {
    std::uint32_t c = 0;
    const int length = DecodeUtf8(line, at, &c);
    const std::size_t size = length == 0 ? 1 : static_cast<std::size_t>(length);
    const bool named = length != 0 && InvisibleName(c) != nullptr;
    if (named && message.find(line.substr(at, size)) != std::string::npos) return column;
    at += size;
  }
  return 0;
}

}  // namespace platebif

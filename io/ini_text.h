#ifndef PLATEBIF_IO_INI_TEXT_H_
#define PLATEBIF_IO_INI_TEXT_H_

#include <string>
#include <string_view>
#include <vector>

namespace platebif {

// One "key = value" line of an INI text.
struct IniEntry {
  int line = 0;         // 1-based line number in the text
  std::string section;  // the last "[section]" above it; empty before the first one
  std::string key;      // the text before '=', trimmed
  std::string value;    // the text after '=', trimmed, comment removed; may be empty
  // "section.key", or "key" outside any section.
  std::string Name() const { return section.empty() ? key : section + "." + key; }
};

// Why an INI text was refused. line = 0: the text as a whole (not text at
// all); otherwise the 1-based line, and the message does not repeat it.
struct IniError {
  int line = 0;
  std::string message;
};

// Parses the grammar of boost::program_options::parse_config_file, with the
// line numbers Boost does not give and strict text checks:
//  * a '#' starts a comment that runs to the end of its line;
//  * spaces and tabs around a line, a section name, a key and a value are
//    trimmed; a CR before the LF (Windows line ends) is dropped, and a UTF-8
//    byte-order mark at the start is skipped;
//  * "[section]" (non-empty, no '[', ']' or '=' inside) starts a section;
//  * "key = value" (non-empty key without '[' or ']') is an entry; the value
//    runs to the comment or the line end and may be empty or contain '=';
//  * a blank or comment-only line is nothing.
// Refused with IniError (first problem only; `entries` then holds the lines
// before it):
//   line 0: "is not a text file (NUL byte on line 2, column 5, counted in characters)", the same for
//     another control character ("control character 0x1b"), and "is not UTF-8
//     text (byte 0xff on line 3, column 1, counted in characters)" for invalid UTF-8 (overlong forms,
//     surrogates, code points above U+10FFFF, truncated sequences);
//   line N: "'nu 0.3' is neither a [section] header nor key = value",
//     "'[]' names no section", "'= 0.3' has no key before '='".
// The entries come in file order; repeated keys are all kept (the caller
// decides what a repetition means).
bool ParseIniText(std::string_view text, std::vector<IniEntry>* entries, IniError* error);

}  // namespace platebif

#endif  // PLATEBIF_IO_INI_TEXT_H_

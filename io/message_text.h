#ifndef PLATEBIF_IO_MESSAGE_TEXT_H_
#define PLATEBIF_IO_MESSAGE_TEXT_H_

#include <string>

namespace platebif {

// A one-line message as a terminal should show it, whatever a user's file
// put into it:
//   - every character a reader cannot see is named where it stands:
//     control characters, U+00A0 (no-break space), U+00AD (soft hyphen),
//     U+200B..U+200D, U+2060 and U+FEFF (byte order mark) become
//     "<U+00A0 no-break space>", "<U+FEFF byte order mark>", ...;
//     a byte that is not UTF-8 becomes "<0xHH>";
//   - a run of more than kLongestShownRun bytes without a space (a 500 kB key,
//     say) is cut to its first kShownPrefix bytes and "...(N bytes)".
// Ordinary text, UTF-8 letters and symbols included, is kept as it is.
inline constexpr std::size_t kLongestShownRun = 120;
inline constexpr std::size_t kShownPrefix = 60;
std::string ReadableMessage(const std::string& text);

// Where an invisible character a message quotes stands in the text it came
// from (a scene file's line, a command-line argument): the 1-based column,
// counted in characters (code points; a byte that is not UTF-8 counts one),
// of the first UTF-8 character of `line` that ReadableMessage names and whose bytes
// `message` contains; 0 if there is none.
std::size_t InvisibleCharacterColumn(const std::string& line, const std::string& message);

}  // namespace platebif

#endif  // PLATEBIF_IO_MESSAGE_TEXT_H_

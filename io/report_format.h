#ifndef PLATEBIF_IO_REPORT_FORMAT_H_
#define PLATEBIF_IO_REPORT_FORMAT_H_

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

namespace platebif {

// The one number formatter of platebif's text, std::to_chars throughout (the
// same text in every locale): FormatShortest for values that must read back
// (data files, options the reader set), FormatForReport and FormatScientific
// for a fixed number of significant digits in reports and messages.

// `text` of a to_chars call into `buffer` (enough for any double at any
// precision platebif asks for; a failure leaves the empty string).
// printf into a std::string of any length, for the fixed-width rows of the
// text reports, which are then written to the command's own stream
// (cli/command_io.h), not to stdout.
template <typename... Args>
std::string Printf(const char* format, Args... args) {
  const int length = std::snprintf(nullptr, 0, format, args...);
  if (length <= 0) return std::string();
  std::string text(static_cast<std::size_t>(length) + 1, '\0');
  std::snprintf(text.data(), text.size(), format, args...);
  text.pop_back();
  return text;
}

template <typename... Format>
std::string ToChars(double value, Format... format) {
  char buffer[128];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value, format...);
  return result.ec == std::errc() ? std::string(buffer, result.ptr) : std::string();
}

// A number for a human-readable message or report (not for data files):
// `digits` significant digits, printf's %.<digits>g.
inline std::string FormatForReport(double value, int digits = 12) {
  return ToChars(value, std::chars_format::general, digits);
}

// `digits` digits after the point in scientific notation, printf's
// %.<digits>e ("1.3e-11"), for error estimates and tolerances in reports.
inline std::string FormatScientific(double value, int digits) {
  return ToChars(value, std::chars_format::scientific, digits);
}

// The shortest decimal that reads back as `value` exactly, so a message shows
// what was set ("0.7", "1e-10", not "0.69999999999999996"); "nan", "inf",
// "-inf". For values the reader typed or set in an option.
inline std::string FormatShortest(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0.0 ? "inf" : "-inf";
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

using ReportClock = std::chrono::steady_clock;

// Wall-clock seconds since `start`, for the timings of a Summary.
inline double SecondsSince(ReportClock::time_point start) {
  return std::chrono::duration<double>(ReportClock::now() - start).count();
}

}  // namespace platebif

#endif  // PLATEBIF_IO_REPORT_FORMAT_H_

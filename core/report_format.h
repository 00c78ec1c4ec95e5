#ifndef PLATEBIF_CORE_REPORT_FORMAT_H_
#define PLATEBIF_CORE_REPORT_FORMAT_H_

#include <charconv>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

namespace platebif {

// A number for a human-readable message or report (not for data files,
// which print 17 digits): `digits` significant digits.
inline std::string FormatForReport(double value, int digits = 12) {
  std::ostringstream out;
  out.precision(digits);
  out << value;
  return out.str();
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

#endif  // PLATEBIF_CORE_REPORT_FORMAT_H_

#ifndef PLATEBIF_CORE_REPORT_FORMAT_H_
#define PLATEBIF_CORE_REPORT_FORMAT_H_

#include <chrono>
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

using ReportClock = std::chrono::steady_clock;

// Wall-clock seconds since `start`, for the timings of a Summary.
inline double SecondsSince(ReportClock::time_point start) {
  return std::chrono::duration<double>(ReportClock::now() - start).count();
}

}  // namespace platebif

#endif  // PLATEBIF_CORE_REPORT_FORMAT_H_

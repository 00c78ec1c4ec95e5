#include "problems/option_values.h"

#include <charconv>
#include <cmath>

namespace platebif {

std::string FormatOptionValue(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0.0 ? "inf" : "-inf";
  // std::to_chars gives the shortest form that reads back exactly ("100", "0.7").
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace platebif

#include "problems/option_values.h"

#include "core/report_format.h"

namespace platebif {

std::string FormatOptionValue(double value) { return FormatShortest(value); }

}  // namespace platebif

#include "settings/trace_settings.h"

#include <sstream>

namespace platebif {

std::string ToString(LoadParameter parameter) {
  switch (parameter) {
    case LoadParameter::kP: return "p";
    case LoadParameter::kA: return "A";
    case LoadParameter::kGamma2: return "gamma2";
    case LoadParameter::kOmega: return "Omega";
  }
  return "unknown";
}

bool FromString(const std::string& name, LoadParameter* parameter) {
  for (const LoadParameter candidate :
       {LoadParameter::kP, LoadParameter::kA, LoadParameter::kGamma2, LoadParameter::kOmega}) {
    if (name == ToString(candidate)) {
      *parameter = candidate;
      return true;
    }
  }
  return false;
}

std::string TraceSettings::Describe() const {
  std::ostringstream out;
  out << ToString(parameter) << " from " << from << " to " << to << " (lambda " << lambda_from << " .. " << lambda_to
      << ", start " << lambda_start << ")";
  return out.str();
}

BifurcationDiagramBuilder::Options TraceBuilderDefaults() {
  BifurcationDiagramBuilder::Options options;
  options.continuation.max_points = kTraceMaxPoints;
  return options;
}

}  // namespace platebif

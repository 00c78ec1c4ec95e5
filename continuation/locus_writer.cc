#include "continuation/locus_writer.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace platebif {
namespace {

std::string Number(double value) {
  if (!std::isfinite(value)) return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

}  // namespace

std::string LocusCsv(const EigenvalueLocus::Result& locus, const LocusPresentation& presentation) {
  std::ostringstream out;
  out << presentation.parameter_name << ",lambda,sigma,physical,kappa,parity,one_mode,rank,iterations,arclength\n";
  for (const LocusPoint& point : locus.points) {
    const double physical = presentation.physical && std::isfinite(point.lambda)
                                ? presentation.physical(point.lambda, point.mu)
                                : std::nan("");
    out << Number(point.mu) << "," << Number(point.lambda) << "," << Number(point.sigma) << "," << Number(physical)
        << "," << Number(point.kappa) << "," << (presentation.parity ? presentation.parity(point.mode) : "") << ","
        << Number(presentation.reference ? presentation.reference(point.mu) : std::nan("")) << "," << point.rank << ","
        << point.iterations << "," << Number(point.arclength) << "\n";
  }
  return out.str();
}

void WriteLocusEventsJson(const EigenvalueLocus::Result& locus, const LocusPresentation& presentation,
                          JsonWriter* json) {
  json->Key("events");
  json->BeginArray();
  for (const LocusEvent& event : locus.events) {
    json->BeginObject();
    json->Field("type", ToString(event.type));
    json->Field(presentation.parameter_name, event.mu);
    json->Field("lambda", event.lambda);
    json->Field("sigma", event.sigma);
    json->Field("physical", presentation.physical && std::isfinite(event.lambda)
                                ? presentation.physical(event.lambda, event.mu)
                                : std::nan(""));
    json->Key("bracket");
    json->BeginArray();
    json->Number(event.bracket_low);
    json->Number(event.bracket_high);
    json->EndArray();
    json->Field("precision", event.precision);
    json->Field("converged", event.converged);
    json->Field("status", ToString(event.status));
    json->Field("message", event.message);
    json->EndObject();
  }
  json->EndArray();
  json->Key("summary");
  json->BeginObject();
  json->Field("status", EigenvalueLocus::ToString(locus.summary.status));
  json->Field("message", locus.summary.message);
  json->Field("points", locus.summary.points);
  json->Field("corrector_iterations", locus.summary.corrector_iterations);
  json->Field("total_s", locus.summary.seconds_total);
  json->Field("trace_s", locus.summary.seconds_trace);
  json->Field("events_s", locus.summary.seconds_events);
  json->EndObject();
}

}  // namespace platebif

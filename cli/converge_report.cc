#include "cli/converge_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <tuple>

#include "io/json_writer.h"
#include "io/report_format.h"
#include "output/scene_json.h"

namespace platebif {
namespace {

std::optional<double> Finite(double value) {
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::string Number(double value, const char* format) { return std::isfinite(value) ? Printf(format, value) : "-"; }

// A condition number; beyond 1/eps its smallest eigenvalue is rounding, and so is the number.
std::string Condition(double value) { return value > 1e16 ? std::string(">1e16") : Number(value, "%.2e"); }

// An error column: the difference to the reference, or "~estimate" for the reference itself.
std::string ErrorText(const StudiedValue& value) {
  if (std::isfinite(value.difference)) return Printf("%.1e", value.difference);
  if (std::isfinite(value.estimate)) return Printf("~%.0e", value.estimate);
  return "-";
}

std::string RunName(const RitzSettings& ritz) {
  return ToString(ritz.basis) + " " + std::to_string(ritz.nx) + "x" + std::to_string(ritz.ny) + " " +
         ToString(ritz.symmetry);
}

std::string LoadSymbol(const Scene& scene) { return scene.kind == SceneKind::kRotation ? "gamma_c^2" : "p_c"; }

void WriteRitzJson(const RitzSettings& ritz, int size, JsonWriter* json) {
  json->BeginObject();
  json->Field("basis", ToString(ritz.basis));
  json->Field("nx", ritz.nx);
  json->Field("ny", ritz.ny);
  json->Field("symmetry", ToString(ritz.symmetry));
  json->Field("size", size);
  if (ritz.basis == RitzBasisKind::kGraded) {
    json->Field("degree", ritz.GradedDegree());
    json->Field("grading", ritz.GradedGrading());
  }
  json->EndObject();
}

void WriteValueJson(const std::string& key, const StudiedValue& value, JsonWriter* json) {
  json->Key(key);
  json->BeginObject();
  json->Field("value", Finite(value.value));
  json->Field("difference", Finite(value.difference));
  json->Field("estimate", Finite(value.estimate));
  json->Field("error", Finite(value.Error()));
  json->Field("increased", value.increased);
  json->EndObject();
}

void WriteEstimateJson(const std::string& key, const RefinementEstimate& estimate, JsonWriter* json) {
  json->Key(key);
  json->BeginObject();
  json->Field("model", ToString(estimate.model));
  json->Field("rate", Finite(estimate.rate));
  json->Field("extrapolated", Finite(estimate.extrapolated));
  json->Field("description", estimate.Describe());
  json->EndObject();
}

constexpr const char* kReferenceRule =
    "per quantity, the run with the smallest refinement estimate of that quantity (the most accurate by its own "
    "evidence); without estimates, the lowest upper bound";
constexpr const char* kDifferenceRule = "|value - reference| / |reference|";
constexpr const char* kEstimateRule =
    "the run's own estimate, as modes makes it (docs/accuracy.md): from it and the three runs before it in its "
    "series, in their asymptotic regime, the rate capped by the corner singularity the basis lacks; unless the "
    "most accurate run of the same subspace (by its own estimate) shows it more than twice too small: then, and "
    "for a run without its own, the difference to that run plus that run's estimate; - where none is certified";
constexpr const char* kPostBuckledMethod =
    "PostBuckledSolver: Koiter predictor q = eps v, lambda - lambda_c = kappa eps^2, then exact Newton at fixed "
    "lambda (the continuation engine's corrector), load steps (lambda - lambda_c) x 4";

}  // namespace

namespace {

// The columns' legend and each quantity's reference run.
void WriteConvergeLegend(const ConvergeReport& report, const std::string& critical, const std::string& controlled,
                         std::ostream& out) {
  const Scene& scene = report.setup.scene;
  const ConvergenceStudy::Summary& summary = report.summary;
  const std::string load = scene.LoadName().empty() ? "load" : scene.LoadName();
  out << "columns:\n";
  if (summary.has_critical_load) {
    out << "  " << critical << "     first critical load of the trivial branch, (K_b + lambda G) v = 0\n";
  }
  out << "  varpi_1^2  lowest eigenvalue of K_T phi = varpi^2 M phi at the scene's " << load << " = "
      << Printf("%.10g", scene.load) << "\n";
  if (std::isfinite(summary.post_load)) {
    out << "  tip       W(1, 1/2)/h of the buckled state at " << load << " = "
        << Printf("%.6g", summary.post_load_factor) << " x " << critical
        << "(reference) = " << Printf("%.10g", summary.post_load) << "\n"
        << "            (" << kPostBuckledMethod << ")\n";
  }
  out << "  d_*       " << kDifferenceRule << ", the reference being " << kReferenceRule
      << "; ~ marks the reference's own estimate\n"
      << "  est       the estimate of " << controlled << ": " << kEstimateRule << "\n"
      << "  UP        an upper-bound value (" << critical
      << ", varpi_1^2) above the previous run's of its nested series by more than 1e-14 relative: ill-conditioning\n"
      << "  cond(M), cond(K_b)  2-norm condition numbers of the mass and bending matrices (>1e16: beyond\n"
      << "            double precision, the smallest eigenvalue is rounding); times in seconds\n";
  for (const auto& [name, index, field] :
       {std::tuple<std::string, int, StudiedValue ConvergenceRun::*>{critical, summary.reference_critical_load,
                                                                     &ConvergenceRun::critical_load},
        {"varpi_1^2", summary.reference_varpi_squared, &ConvergenceRun::varpi_squared},
        {"tip", summary.reference_tip, &ConvergenceRun::tip}}) {
    if (index < 0) continue;
    const ConvergenceRun& reference = summary.runs[index];
    out << "reference of " << name << ": " << reference.ritz.Describe() << ", " << name << " = "
        << Number((reference.*field).value, "%.16g") << " (its estimate " << Number((reference.*field).estimate, "%.1e")
        << ")\n";
  }
}

// One series' table of runs and its observed convergence.
void WriteConvergeSeries(const ConvergeReport& report, const ConvergenceStudy::SeriesReport& series,
                         const std::string& critical, std::ostream& out) {
  const ConvergenceStudy::Summary& summary = report.summary;
  const auto controlled_value = [&](const ConvergenceRun& run) -> const StudiedValue& {
    return summary.has_critical_load ? run.critical_load : run.varpi_squared;
  };
  out << "\n" << series.name << "\n";
  out << Printf("  %3s %3s %5s %18s %8s %8s %2s %18s %8s %14s %8s %9s %9s %8s %8s\n", "nx", "ny", "n", critical.c_str(),
                "d_pc", "est", "", "varpi_1^2", "d_w2", "tip W/h", "d_tip", "cond(M)", "cond(K_b)", "t_direct",
                "t_post");
  for (size_t i = 0; i < summary.runs.size(); ++i) {
    const ConvergenceRun& run = summary.runs[i];
    if (run.series != series.name) continue;
    std::string marks;
    if (static_cast<int>(i) == summary.reference) marks += "  <- reference";
    if (static_cast<int>(i) == summary.reference_tip && summary.reference_tip != summary.reference) {
      marks += "  <- tip reference";
    }
    if (static_cast<int>(i) == summary.tolerance_pick) marks += "  <- --tol " + Printf("%.0e", report.tolerance);
    if (!run.success) marks += "  FAILED: " + run.message;
    if (run.post_buckling.status != PostBuckledSolver::Summary::Status::kNotRun && !run.post_buckling.IsUsable()) {
      marks += "  post-buckled: " + run.post_buckling.message;
    }
    const bool up = run.critical_load.increased || run.varpi_squared.increased;
    out << Printf("  %3d %3d %5d %18s %8s %8s %2s %18s %8s %14s %8s %9s %9s %8.3f %8s%s\n", run.ritz.nx, run.ritz.ny,
                  run.size, Number(run.critical_load.value, "%.16g").c_str(), ErrorText(run.critical_load).c_str(),
                  Number(controlled_value(run).estimate, "%.1e").c_str(), up ? "UP" : "",
                  Number(run.varpi_squared.value, "%.16g").c_str(), ErrorText(run.varpi_squared).c_str(),
                  Number(run.tip.value, "%.10g").c_str(), ErrorText(run.tip).c_str(),
                  Condition(run.mass_condition).c_str(), Condition(run.bending_condition).c_str(), run.seconds_direct,
                  run.post_buckling.status == PostBuckledSolver::Summary::Status::kNotRun
                      ? "-"
                      : Printf("%.1e", run.seconds_post).c_str(),
                  marks.c_str());
  }
  out << "  observed (last three runs): ";
  if (summary.has_critical_load) out << critical << " " << series.critical_load.Describe() << "; ";
  out << "varpi_1^2 " << series.varpi_squared.Describe();
  if (std::isfinite(summary.post_load)) out << "; tip " << series.tip.Describe();
  out << "\n";
}

}  // namespace

void WriteConvergeText(const ConvergeReport& report, std::ostream& out) {
  const Scene& scene = report.setup.scene;
  const ConvergenceStudy::Summary& summary = report.summary;
  const std::string critical = LoadSymbol(scene);
  // The quantity --tol controls: the first critical load, or without one the lowest varpi^2.
  const std::string controlled = summary.has_critical_load ? critical : "varpi_1^2";
  out << scene.Describe();
  WriteConvergeLegend(report, critical, controlled, out);
  for (const ConvergenceStudy::SeriesReport& series : summary.series)
    WriteConvergeSeries(report, series, critical, out);
  if (std::isfinite(report.tolerance)) {
    const DiscretizationChoice& choice = summary.choice;
    out << "\n--tol " << Printf("%.0e", report.tolerance) << ": " << choice.ritz.Describe() << " (estimated in "
        << RunName(choice.estimated_in) << "): estimated relative error "
        << (std::isfinite(choice.estimate) ? Printf("%.2e", choice.estimate) : std::string("not certified")) << " in "
        << choice.quantity << (choice.reached ? " <= tol" : " > tol: not reached by the sequence") << " ("
        << choice.refinement.Describe() << ")\n";
  }
  for (const std::string& warning : summary.warnings) out << "warning: " << warning << "\n";
  out << "\n" << summary.BriefReport() << "\n";
  if (summary.status != ConvergenceStudy::Summary::Status::kCompleted) out << "  " << summary.message << "\n";
}

namespace {

void WriteConvergeRulesJson(JsonWriter* json) {
  json->Key("rules");
  json->BeginObject();
  json->Field("reference", kReferenceRule);
  json->Field("difference", kDifferenceRule);
  json->Field("estimate", kEstimateRule);
  json->Field("increased", "an upper-bound value above the previous run's of its nested series by > 1e-14 relative");
  json->EndObject();
}

void WritePostBucklingLoadJson(const Scene& scene, const ConvergenceStudy::Summary& summary, JsonWriter* json) {
  json->Key("post_buckling");
  json->BeginObject();
  json->Field("load_factor", Finite(summary.post_load_factor));
  json->Field("load", Finite(summary.post_load));
  json->Field("physical_load", Finite(scene.PhysicalLoad(summary.post_load)));
  json->Field("method", kPostBuckledMethod);
  json->EndObject();
}

void WriteReferenceJson(const ConvergenceStudy::Summary& summary, JsonWriter* json) {
  json->Key("reference");
  if (summary.reference >= 0) {
    const ConvergenceRun& reference = summary.runs[summary.reference];
    json->BeginObject();
    json->Field("index", summary.reference);
    json->Key("discretization");
    WriteRitzJson(reference.ritz, reference.size, json);
    json->Field("critical_load", Finite(reference.critical_load.value));
    json->Field("varpi2", Finite(reference.varpi_squared.value));
    json->Field("tip", Finite(reference.tip.value));
    json->EndObject();
  } else {
    json->Null();
  }
}

// One run's post-buckled state.
void WriteRunPostBucklingJson(const ConvergenceRun& run, JsonWriter* json) {
  json->Key("post_buckling");
  json->BeginObject();
  json->Field("status", PostBuckledSolver::ToString(run.post_buckling.status));
  json->Field("message", run.post_buckling.message);
  json->Field("kappa", Finite(run.post_buckling.kappa));
  json->Field("predicted_tip", Finite(run.post_buckling.predicted_tip));
  json->Field("morse_index", run.post_buckling.morse_index);
  json->Field("load_steps", run.post_buckling.load_steps);
  json->Field("newton_iterations", run.post_buckling.newton_iterations);
  json->Field("residual", Finite(run.post_buckling.residual_norm));
  json->EndObject();
}

void WriteRunJson(const ConvergenceStudy::Summary& summary, size_t i, JsonWriter* json) {
  const ConvergenceRun& run = summary.runs[i];
  json->BeginObject();
  json->Field("index", static_cast<int>(i));
  json->Field("series", run.series);
  json->Key("discretization");
  WriteRitzJson(run.ritz, run.size, json);
  json->Field("success", run.success);
  json->Field("message", run.message);
  json->Field("reference", static_cast<int>(i) == summary.reference);
  json->Field("tolerance_pick", static_cast<int>(i) == summary.tolerance_pick);
  json->Field("cond_mass", Finite(run.mass_condition));
  json->Field("cond_bending", Finite(run.bending_condition));
  WriteValueJson("critical_load", run.critical_load, json);
  WriteValueJson("second_critical_load", run.second_critical_load, json);
  json->Field("critical_symmetry", std::isfinite(run.critical_load.value) ? ToString(run.critical_symmetry) : "");
  WriteValueJson("varpi2", run.varpi_squared, json);
  json->Field("varpi", Finite(run.varpi));
  WriteValueJson("tip", run.tip, json);
  WriteRunPostBucklingJson(run, json);
  json->Field("seconds_direct", run.seconds_direct);
  json->Field("seconds_post", run.seconds_post);
  json->Field("seconds_condition", run.seconds_condition);
  json->EndObject();
}

void WriteSeriesJson(const ConvergenceStudy::Summary& summary, JsonWriter* json) {
  json->Key("series");
  json->BeginArray();
  for (const ConvergenceStudy::SeriesReport& series : summary.series) {
    json->BeginObject();
    json->Field("name", series.name);
    WriteEstimateJson("critical_load", series.critical_load, json);
    WriteEstimateJson("varpi2", series.varpi_squared, json);
    WriteEstimateJson("tip", series.tip, json);
    json->EndObject();
  }
  json->EndArray();
}

void WriteToleranceJson(const ConvergeReport& report, JsonWriter* json) {
  const ConvergenceStudy::Summary& summary = report.summary;
  json->Key("tolerance");
  if (std::isfinite(report.tolerance)) {
    const DiscretizationChoice& choice = summary.choice;
    json->BeginObject();
    json->Field("tol", report.tolerance);
    json->Field("reached", choice.reached);
    json->Field("quantity", choice.quantity);
    json->Key("pick");
    WriteRitzJson(choice.ritz, choice.size, json);
    json->Key("estimated_in");
    WriteRitzJson(choice.estimated_in, summary.tolerance_pick >= 0 ? summary.runs[summary.tolerance_pick].size : 0,
                  json);
    json->Field("run", summary.tolerance_pick);
    json->Field("value", Finite(choice.value));
    json->Field("estimate", Finite(choice.estimate));
    json->Field("model", ToString(choice.refinement.model));
    json->Field("rate", Finite(choice.refinement.rate));
    json->Field("rule",
                "the run of least work (a trace's cost, n^2 G + 42 nq ny^2 + 2.1 n^3) whose estimate (rules.estimate) "
                "is <= tol; model and rate: the rate observed at it and the two runs before it");
    json->EndObject();
  } else {
    json->Null();
  }
}

}  // namespace

void WriteConvergeJson(const ConvergeReport& report, std::ostream& out) {
  const Scene& scene = report.setup.scene;
  const ConvergenceStudy::Summary& summary = report.summary;
  JsonWriter json(&out);
  json.BeginObject();
  json.Field("schema", kJsonSchema);
  json.Field("command", "converge");
  WriteSceneJson(scene, &json);
  // The discretization the study was asked about (its runs follow under "runs").
  json.Key("ritz");
  WriteRitzJson(report.setup.ritz, 0, &json);
  WriteConvergeRulesJson(&json);
  WritePostBucklingLoadJson(scene, summary, &json);
  WriteReferenceJson(summary, &json);
  json.Key("runs");
  json.BeginArray();
  for (size_t i = 0; i < summary.runs.size(); ++i) WriteRunJson(summary, i, &json);
  json.EndArray();
  WriteSeriesJson(summary, &json);
  WriteToleranceJson(report, &json);
  json.Key("warnings");
  json.BeginArray();
  for (const std::string& warning : summary.warnings) json.String(warning);
  json.EndArray();
  json.Key("status");
  json.BeginObject();
  json.Field("status", ConvergenceStudy::ToString(summary.status));
  json.Field("message", summary.message);
  json.EndObject();
  json.Field("seconds_total", summary.seconds_total);
  json.EndObject();
  out << "\n";
}

std::string ConvergePlotData(const ConvergeReport& report) {
  const ConvergenceStudy::Summary& summary = report.summary;
  const auto error = [](const StudiedValue& value) {
    const double e = value.Error();
    return e > 0.0 && std::isfinite(e) ? Printf("%.6e", e) : std::string("?");
  };
  std::ostringstream out;
  bool first = true;
  for (const ConvergenceStudy::SeriesReport& series : summary.series) {
    if (!first) out << "\n\n";
    first = false;
    out << "# " << series.name << "\n# nx n seconds_direct error_p seconds_total error_tip error_varpi2\n";
    for (const ConvergenceRun& run : summary.runs) {
      if (run.series != series.name) continue;
      out << run.ritz.nx << " " << run.size << " " << Printf("%.6e", run.seconds_direct) << " "
          << error(run.critical_load) << " " << Printf("%.6e", run.seconds_direct + run.seconds_post) << " "
          << error(run.tip) << " " << error(run.varpi_squared) << "\n";
    }
  }
  return out.str();
}

// The error against the problem size n (column 2 of the data), every point
// labelled with its nx: wall times of 0.1 ms are timer noise, n is not. The
// picture size and font are those of platebif plot (1000 x 700, DejaVu Sans
// 12); with a post-buckled load the tip error is a second panel below.
std::string ConvergePlotScript(const ConvergeReport& report, const std::string& data_file,
                               const std::string& picture_stem) {
  const ConvergenceStudy::Summary& summary = report.summary;
  const std::string critical = LoadSymbol(report.setup.scene);
  const bool with_tip = std::isfinite(summary.post_load);
  const std::string first_quantity = summary.has_critical_load ? critical : "varpi_1^2";
  const int first_column = summary.has_critical_load ? 4 : 7;
  const auto panel = [&](int column) {
    std::string text = "  plot ";
    for (size_t s = 0; s < summary.series.size(); ++s) {
      const std::string data = "'" + data_file + "' index " + std::to_string(s);
      text += (s ? ", " : "") + data + " using 2:" + std::to_string(column) + " with linespoints lw 2 pt 7 title '" +
              summary.series[s].name + "' noenhanced, " + data + " using 2:" + std::to_string(column) +
              ":(sprintf('%d', int($1))) with labels offset char 0.6, 0.7 font ',9' notitle";
    }
    return text + "\n";
  };
  // The n axis spans the data (a factor 1.25 of margin, so the end labels
  // fit), not the enclosing decades, which would leave most of it empty.
  int n_min = 0, n_max = 0;
  for (const ConvergenceRun& run : summary.runs) {
    if (run.size <= 0) continue;
    n_min = n_min == 0 ? run.size : std::min(n_min, run.size);
    n_max = std::max(n_max, run.size);
  }
  std::ostringstream out;
  out << "# platebif converge: error against the problem size n, points labelled with nx (gnuplot " << data_file
      << " -> " << picture_stem << ".png/.svg)\n"
      << "set datafile missing '?'\n"
      << "set logscale xy\nset grid\nset key top right\nset format y '10^{%L}'\n";
  if (n_min > 0) {
    out << "set xrange [" << Printf("%.6g", n_min / 1.25) << ":" << Printf("%.6g", n_max * 1.25)
        << "]\nset xtics 1, 2   # powers of 2: labels inside a range narrower than a decade\n";
  }
  out << "do for [format in 'png svg'] {\n"
      << "  if (format eq 'png') { set terminal pngcairo size 1000," << (with_tip ? 1000 : 700)
      << " enhanced font 'DejaVu Sans,12' }"
      << " else { set terminal svg size 1000," << (with_tip ? 1000 : 700) << " enhanced font 'DejaVu Sans,12' }\n"
      << "  set output '" << picture_stem << ".'.format\n"
      << "  set multiplot layout " << (with_tip ? 2 : 1) << ",1\n"
      << "  set xlabel 'problem size n (Ritz functions); labels: nx'\n  set ylabel 'relative error of "
      << first_quantity << "'\n"
      << "  set title '" << first_quantity << "'\n"
      << panel(first_column);
  if (with_tip) {
    out << "  set ylabel 'relative error of the tip W/h'\n"
        << "  set title 'tip W/h at " << report.setup.scene.LoadName() << " = " << Printf("%.6g", summary.post_load)
        << "'\n"
        << panel(6);
  }
  out << "  unset multiplot\n  set output\n}\n";
  return out.str();
}

}  // namespace platebif

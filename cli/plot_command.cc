#include "cli/plot_command.h"
#include "cli/command_io.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include <boost/program_options.hpp>

#include "cli/exit_codes.h"
#include "cli/gnuplot_runner.h"
#include "cli/interrupt_signal.h"
#include "cli/shape_pictures.h"
#include "io/atomic_file.h"
#include "io/text_file.h"
#include "io/usage_error.h"
#include "output/diagram_files.h"
#include "output/locus_plot_script.h"
#include "output/shape_plot_script.h"
#include "problems/plate_basis.h"
#include "settings/scene_file.h"
#include "studies/campbell_crossing.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;

constexpr const char* kUsage =
    "usage: platebif plot DIR [--load dimensionless|physical] [--campbell] [--format png,svg,pdf,tex] [--frequencies "
    "K]";
constexpr double kGnuplotTimeoutSeconds = 300.0;

po::options_description PlotOptionsDescription() {
  po::options_description options("Options");
  options.add_options()("help,h", "print this help and exit")(
      "load", po::value<std::string>()->value_name("AXIS"),
      "load axis: dimensionless (p or gamma^2, default) | physical (A [m/s^2] or Omega [rad/s]; needs a "
      "physical plate)")(
      "campbell", po::bool_switch(),
      "also draw the Campbell chart of a rotation scene: frequencies [Hz] against the spin rate [rpm] "
      "(varpi against gamma without a physical plate)")(
      "format", po::value<std::string>()->value_name("LIST"),
      "picture formats, comma separated, of png, svg, pdf, tex (LaTeX: NAME.tex + NAME.eps); default png,svg")(
      "frequencies", po::value<std::string>()->value_name("K"),
      "natural frequencies varpi_1..varpi_K to draw; default min(3, the modes traced)");
  return options;
}

void PrintHelp(const po::options_description& options, std::ostream& out) {
  out << kUsage << "\n\n"
      << "Draws the pictures of a platebif trace output directory DIR with gnuplot, from its\n"
         "files only, into DIR: bifurcation.png|svg (load against tip deflection W/h, stable\n"
         "branches solid, unstable dashed, special points labelled), frequencies.png|svg (the\n"
         "natural frequencies varpi_i against the load along every branch) and, with --campbell,\n"
         "campbell.png|svg. The gnuplot script is left in DIR/plot.gp: edit it to restyle, then\n"
         "run `gnuplot plot.gp` in DIR.\n\n"
      << options << "\n";
}

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, ',')) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.emplace_back();
  return parts;
}

struct PlotRequest {
  bool help = false;
  std::string directory;
  PlotOptions options;
};

PlotRequest ParsePlotArguments(int argc, char** argv, std::ostream& help_out) {
  const po::options_description options = PlotOptionsDescription();
  po::options_description all;
  all.add(options).add_options()("dir", po::value<std::vector<std::string>>());
  po::positional_options_description positional;
  positional.add("dir", -1);
  PlotRequest request;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--help" || argument == "-h") {
      PrintHelp(options, help_out);
      request.help = true;
      return request;
    }
  }
  po::variables_map values;
  // No prefix guessing: --freq must not silently mean --frequencies.
  const int style = po::command_line_style::unix_style & ~po::command_line_style::allow_guessing;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).style(style).run(), values);
    po::notify(values);
  } catch (const po::unknown_option& error) {
    throw UsageError("unrecognised option '" + error.get_option_name() + "' (see platebif plot --help)");
  } catch (const po::error& error) {
    throw UsageError(error.what());
  }
  const std::vector<std::string> directories =
      values.count("dir") ? values["dir"].as<std::vector<std::string>>() : std::vector<std::string>();
  if (directories.empty()) {
    throw UsageError("missing the diagram directory DIR (the --out of platebif trace); " + std::string(kUsage));
  }
  if (directories.size() > 1) {
    throw UsageError("unexpected argument '" + directories[1] + "'; give one directory");
  }
  request.directory = directories.front();
  if (values.count("load")) {
    const std::string load = values["load"].as<std::string>();
    if (!FromString(load, &request.options.load)) {
      throw UsageError("--load " + load + ": not a load axis; give dimensionless or physical");
    }
  }
  request.options.campbell = values["campbell"].as<bool>();
  if (values.count("format")) {
    const std::string list = values["format"].as<std::string>();
    request.options.formats.clear();
    for (const std::string& name : SplitCommas(list)) {
      PictureFormat format;
      if (!FromString(name, &format)) {
        throw UsageError("--format " + list + ": '" + name +
                         "' is not a format; give a comma-separated list of png, svg, pdf, tex");
      }
      for (const PictureFormat given : request.options.formats) {
        if (given == format) throw UsageError("--format " + list + ": " + name + " is given twice");
      }
      request.options.formats.push_back(format);
    }
    if (request.options.formats.empty())
      throw UsageError("--format '': give a comma-separated list of png, svg, pdf, tex");
  }
  if (values.count("frequencies")) {
    const std::string text = values["frequencies"].as<std::string>();
    char* end = nullptr;
    errno = 0;
    const long k = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno != 0) {
      throw UsageError("--frequencies " + text + ": not an integer");
    }
    if (k < 1 || k > 1000) throw UsageError("--frequencies " + text + ": must be at least 1");
    request.options.frequency_count = static_cast<int>(k);
  }
  return request;
}

// gnuplot's cairolatex writes the graphic's path as given to `set output`,
// i.e. inside the staging directory: the .tex must include the graphic beside it.
bool IncludeGraphicBeside(const fs::path& tex, std::string* error) {
  std::string text;
  if (!ReadSmallFile(tex.string(), 64u << 20, &text, error)) return false;
  const std::string staged = "]{" + tex.parent_path().filename().string() + "/";
  for (std::size_t at = text.find(staged); at != std::string::npos; at = text.find(staged, at)) {
    text.replace(at, staged.size(), "]{");
  }
  return WriteFileAtomically(tex.string(), text, error);
}

// Moves the finished pictures from the staging directory into place, each
// by one rename (atomic within a file system).
bool MovePictures(const fs::path& staging, const fs::path& directory, const std::vector<std::string>& pictures,
                  std::string* error) {
  for (const std::string& picture : pictures) {
    std::error_code code;
    const fs::path made = staging / picture;
    if (!fs::is_regular_file(made, code) || fs::file_size(made, code) == 0) {
      *error = "gnuplot did not write " + picture;
      return false;
    }
    if (made.extension() == ".tex" && !IncludeGraphicBeside(made, error)) return false;
    fs::rename(made, directory / picture, code);
    if (code) {
      *error = "cannot move " + made.string() + " to " + (directory / picture).string() + ": " + code.message();
      return false;
    }
  }
  return true;
}

// Removes the staging directory however RenderPictures returns.
class StagingCleanup {
 public:
  explicit StagingCleanup(fs::path path) : path_(std::move(path)) {}
  ~StagingCleanup() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  StagingCleanup(const StagingCleanup&) = delete;
  StagingCleanup& operator=(const StagingCleanup&) = delete;

 private:
  fs::path path_;
};

// A plot killed by SIGKILL leaves its ".plot-staging-PID": removed once that
// process is gone (a live one's may be in use by a plot running now).
void RemoveAbandonedPlotStaging(const fs::path& root) {
  const std::string prefix = ".plot-staging-";
  std::error_code code;
  for (fs::directory_iterator it(root, code), end; !code && it != end; it.increment(code)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid != getpid() && kill(pid, 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

std::string Indented(const std::string& text) {
  std::string indented;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) indented += "  " + line + "\n";
  return indented;
}

// The model a rotation diagram was traced with, from summary.json's scene
// (c, nu, r) and discretization (basis, nx, ny, symmetry); nullptr if they
// do not make one. The graded basis's degree and grading are not in the
// summary: the locator's check against the branch file refuses a model that
// does not reproduce its frequencies.
std::shared_ptr<const PlateModel> RebuildRotationModel(const DiagramFiles& files) {
  if (files.scene_kind != "rotation") return nullptr;
  RitzBasisKind basis;
  ParitySubspace symmetry;
  if (!FromString(files.basis, &basis) || !FromString(files.symmetry, &symmetry)) return nullptr;
  const PlateModelParameters plate{SceneKind::kRotation, files.aspect_ratio, files.poisson_ratio,
                                   files.hub_radius_ratio};
  const RitzSettings ritz = MakeRitzSettings(basis, files.nx, files.ny, symmetry);
  if (!plate.IsValid(nullptr) || !ritz.IsValid(nullptr)) return nullptr;
  // Sizes read from a file: never beyond what a trace may allocate.
  if (DiscretizationMemoryEstimate(ritz) > DiscretizationMemoryBudget()) return nullptr;
  try {
    return std::make_shared<const PlateModel>(plate, MakePlateBasis(ritz, plate));
  } catch (const std::exception&) {
    return nullptr;
  }
}

// Re-solves a Campbell crossing (studies/campbell_crossing.h) of the trivial
// state or of the buckled state of a pitchfork of it once the rebuilt model
// reproduces the file's varpi_k at the bracket's low end: to 1e-9 relative on
// the trivial state (the file holds 17 digits, the eigensolver's rounding is
// ~1e-13), to 1e-7 on a buckled one (both states are Newton solutions to a
// residual of 1e-10, which moves varpi by far less).
// The re-solves poll the signal inside every buckled state's solve and K_T
// assembly (the test seam "assembly"); after a stop none is located, and the
// caller ends interrupted.
CampbellLocator MakeCampbellLocator(std::shared_ptr<const PlateModel> model) {
  if (!model) return {};
  const InterruptPoll interrupted = InterruptSignal::PendingPollIn("assembly");
  return [model, interrupted](const CampbellCrossing& crossing, double* gamma) {
    if (InterruptSignal::Pending()) return false;
    CampbellBracket bracket;
    bracket.order = crossing.order;
    bracket.gamma_low = crossing.gamma_low;
    bracket.gamma_high = crossing.gamma_high;
    bracket.buckled = !crossing.trivial_state;
    // bif1+- from the first pitchfork, as the solver finds it; bifN+- from the one nearest its first row.
    if (bracket.buckled && !crossing.first_buckled) bracket.near_critical_load = crossing.pitchfork_load;
    bracket.mode = crossing.mode_low;
    double varpi = 0.0;
    const double agreement = bracket.buckled ? 1e-7 : 1e-9;
    if (!CampbellFrequency(*model, bracket, crossing.gamma_low, &varpi, interrupted) ||
        !(std::abs(varpi - crossing.varpi_low) <= agreement * std::max(1.0, std::abs(crossing.varpi_low)))) {
      return false;
    }
    // The track is the same ordered eigenvalue at both ends (plot_script
    // asks for no bracket in which two modes swap their order).
    if (crossing.mode_high != crossing.mode_low) return false;
    const LocatedCampbellCrossing located =
        LocateCampbellCrossing(*model, bracket, kCampbellRelativeTolerance, kCampbellMaxEvaluations, interrupted);
    if (located.status != LocatedCampbellCrossing::Status::kLocated) return false;
    *gamma = located.gamma;
    return true;
  };
}

}  // namespace

int RenderPictures(const std::string& directory, const PlotOptions& options, const std::string& command,
                   const CommandIo& io, const std::string& shown_directory) {
  // A shapes directory of its own (platebif modes --shapes DIR) has no diagram: its pictures only.
  if (IsShapeDirectory(directory) && !fs::exists(fs::path(directory) / "summary.json")) {
    return RenderShapePictures(directory, command, io, shown_directory);
  }
  const std::string shown = shown_directory.empty() ? directory : shown_directory;
  const fs::path shown_script = fs::path(shown) / "plot.gp";
  PlotScript script;
  try {
    // A locus directory (platebif locus) gets its own picture; a trace directory the diagrams.
    if (IsLocusDirectory(directory)) {
      script = MakeLocusPlotScript(directory, options);
    } else {
      const DiagramFiles files = ReadDiagramFiles(directory);
      const CampbellLocator locate =
          options.campbell ? MakeCampbellLocator(RebuildRotationModel(files)) : CampbellLocator();
      script = MakePlotScript(files, options, locate);
    }
  } catch (const UsageError& error) {
    io.err << command << ": " << error.what() << "\n";
    return 2;
  }
  if (InterruptSignal::Pending()) {
    // In the Campbell chart's re-solves: its crossings are incomplete.
    io.err << command << ": interrupted by " << InterruptSignal::PendingName()
           << " while the Campbell crossings were located; no picture was changed\n";
    return kExitInterrupted;
  }
  const fs::path root(directory);
  const fs::path script_path = root / "plot.gp";
  std::string error;
  if (!WriteFileAtomically(script_path.string(), script.text, &error)) {
    io.err << command << ": cannot write the gnuplot script " << shown_script.string() << ": " << error << "\n";
    return 1;
  }
  for (const auto& table : script.tables) {
    if (!WriteFileAtomically((root / table.first).string(), table.second, &error)) {
      io.err << command << ": cannot write " << table.first << ": " << error << "\n";
      return 1;
    }
  }
  const std::string gnuplot = FindGnuplot();
  if (gnuplot.empty()) {
    io.err << command << ": " << GnuplotMissingMessage() << "; then run platebif plot " << shown
           << " again (the script " << shown_script.string() << " is written)\n";
    return 1;
  }

  const std::string staging_name = ".plot-staging-" + std::to_string(getpid());
  const fs::path staging = root / staging_name;
  RemoveAbandonedPlotStaging(root);
  std::error_code code;
  fs::remove_all(staging, code);
  if (!fs::create_directory(staging, code)) {
    io.err << command << ": cannot create " << staging.string() << ": " << code.message() << "\n";
    return 1;
  }
  const StagingCleanup cleanup(staging);
  std::string messages, problem;
  const bool ran = RunGnuplot(gnuplot, directory, "plot.gp", "output_prefix = '" + staging_name + "/'",
                              kGnuplotTimeoutSeconds, &messages, &problem);
  if (!ran && InterruptSignal::Pending()) {
    io.err << command << ": " << problem << "; no picture was changed\n";
    return kExitInterrupted;
  }
  if (!ran) {
    io.err << command << ": " << problem << " on " << shown_script.string() << "; no picture was changed"
           << (messages.empty() ? std::string("\n") : ":\n" + Indented(messages));
    return 1;
  }
  if (!messages.empty()) io.err << command << ": gnuplot warned:\n" << Indented(messages);
  if (!MovePictures(staging, root, script.outputs, &error)) {
    io.err << command << ": " << error << "\n";
    return 1;
  }
  io.out << "pictures written to " << shown << ":";
  for (const std::string& picture : script.outputs) io.out << " " << picture;
  io.out << "\n  restyle: edit " << shown_script.string() << ", then run `gnuplot plot.gp` in " << shown << "\n";
  // platebif trace --shapes wrote DIR/shapes/.
  if (IsShapeDirectory((root / "shapes").string())) {
    return RenderShapePictures((root / "shapes").string(), command, io, (fs::path(shown) / "shapes").string());
  }
  return 0;
}

int RunPlotCommand(int argc, char** argv, const CommandIo& io) {
  PlotRequest request;
  try {
    request = ParsePlotArguments(argc, argv, io.out);
  } catch (const UsageError& error) {
    io.err << "platebif plot: " << error.what() << "\n";
    return 2;
  }
  if (request.help) return 0;
  return RenderPictures(request.directory, request.options, "platebif plot", io);
}

}  // namespace platebif

#ifndef PLATEBIF_CLI_SWEEP_PLAN_H_
#define PLATEBIF_CLI_SWEEP_PLAN_H_

#include <cstddef>
#include <string>
#include <vector>

#include "settings/sweep_grid.h"

namespace platebif {

// What a sweep is, as DIR/sweep.json records it (docs/sweeps.md): two runs
// into one directory are the same sweep when command, scene content, grid
// and extra options agree, and then the second resumes the first.
struct SweepPlan {
  std::string command = "modes";  // modes, trace or locus
  std::string scene_file;         // absolute path, as the cases read it
  std::string scene_hash;         // "fnv1a64:<16 hex digits>" of the file's bytes
  SweepGrid grid;
  std::vector<std::string> extra;  // the options after `--`, given to every case

  bool SameSweepAs(const SweepPlan& other) const;  // everything but the scene's path
  // Zero-padded to the digits of the last index: "07" of 64 cases.
  std::string CaseName(std::size_t index) const;
};

// FNV-1a, 64 bits, of `bytes`, as SweepPlan::scene_hash writes it.
std::string ContentHash(const std::string& bytes);

std::string SweepPlanText(const SweepPlan& plan);
// Reads sweep.json; false with the reason for a file that is not one.
bool ParseSweepPlan(const std::string& text, SweepPlan* plan, std::string* error);

// The case's full command line (after `platebif`): the command, --scene, the
// case's values, the extra options, and what the sweep adds: --json for
// modes; --out DIR/cases/<K> --force (and --quiet for trace) for trace and locus.
std::vector<std::string> SweepCaseCommandLine(const SweepPlan& plan, const std::string& directory, std::size_t index);

}  // namespace platebif

#endif  // PLATEBIF_CLI_SWEEP_PLAN_H_

#ifndef PLATEBIF_OUTPUT_SCENE_JSON_H_
#define PLATEBIF_OUTPUT_SCENE_JSON_H_

#include "io/json_writer.h"
#include "problems/plate_basis.h"
#include "problems/scene.h"
#include "settings/scene_file.h"

namespace platebif {

// The "scene" block of every JSON document platebif writes (modes --json,
// converge --json, trace's and locus's summary.json), one layout for all,
// each field documented once in docs/outputs.md "The scene block":
//   kind, c, nu, r (null unless rotation), load_name (null at rest), load,
//   physical (a physical plate was given), physical_load_name,
//   physical_load_unit (null at rest), physical_load (null without a plate),
//   plate {a, b, h, E, rho, D} or null, R (the hub radius [m]) or null.
void WriteSceneJson(const Scene& scene, JsonWriter* json);

// The "discretization" block beside it: model (plate | strip), its one-line
// description, basis, nx, ny, symmetry and the basis size n (null for a
// size <= 0: not known where the document is written).
void WriteDiscretizationJson(PlateModelKind model, const RitzSettings& ritz, int size, JsonWriter* json);

}  // namespace platebif

#endif  // PLATEBIF_OUTPUT_SCENE_JSON_H_

#ifndef PLATEBIF_TESTS_STUDIES_TRANSLATION_SETUP_H_
#define PLATEBIF_TESTS_STUDIES_TRANSLATION_SETUP_H_

#include "settings/scene_file.h"

namespace platebif {

// A translation scene (c, nu) with the given model and explicit ritz sizes in
// the full subspace: the setup a trace on that discretization has.
inline SceneSetup TranslationSetup(PlateModelKind kind, double c, double nu, RitzBasisKind basis, int nx, int ny) {
  SceneSetup setup;
  setup.scene.kind = SceneKind::kTranslation;
  setup.scene.model.kind = SceneKind::kTranslation;
  setup.scene.model.aspect_ratio = c;
  setup.scene.model.poisson_ratio = nu;
  setup.plate_model = kind;
  setup.ritz = MakeRitzSettings(basis, nx, ny, ParitySubspace::kAll);
  setup.ritz_sizes_given = true;
  return setup;
}

}  // namespace platebif

#endif  // PLATEBIF_TESTS_STUDIES_TRANSLATION_SETUP_H_

#ifndef PLATEBIF_TESTS_STUDIES_ROTATION_SETUP_H_
#define PLATEBIF_TESTS_STUDIES_ROTATION_SETUP_H_

#include "settings/scene_file.h"

namespace platebif {

// A rotation scene at hub radius ratio r with a Legendre nx x ny basis in the
// full subspace (the other fields at their defaults): the small-hub tests'
// starting point.
inline SceneSetup RotationSetup(double r, int nx, int ny) {
  SceneSetup setup;
  setup.scene.kind = SceneKind::kRotation;
  setup.scene.model.kind = SceneKind::kRotation;
  setup.scene.model.hub_radius_ratio = r;
  setup.ritz = MakeRitzSettings(RitzBasisKind::kLegendre, nx, ny, ParitySubspace::kAll);
  return setup;
}

}  // namespace platebif

#endif  // PLATEBIF_TESTS_STUDIES_ROTATION_SETUP_H_

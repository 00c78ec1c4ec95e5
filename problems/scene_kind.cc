#include "problems/scene_kind.h"

namespace platebif {

std::string ToString(SceneKind kind) {
  switch (kind) {
    case SceneKind::kRest: return "rest";
    case SceneKind::kTranslation: return "translation";
    case SceneKind::kRotation: return "rotation";
  }
  return "unknown";
}

bool FromString(const std::string& name, SceneKind* kind) {
  for (const SceneKind candidate : {SceneKind::kRest, SceneKind::kTranslation, SceneKind::kRotation}) {
    if (name == ToString(candidate)) {
      *kind = candidate;
      return true;
    }
  }
  return false;
}

}  // namespace platebif

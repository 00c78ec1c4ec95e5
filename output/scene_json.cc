#include "output/scene_json.h"

#include <cmath>
#include <optional>
#include <string>

namespace platebif {
namespace {

// A name that a scene at rest does not have: null there.
void NameOrNull(const Scene& scene, const std::string& name, JsonWriter* json) {
  if (scene.kind == SceneKind::kRest) {
    json->Null();
  } else {
    json->String(name);
  }
}

void WritePhysicalPlate(const Scene& scene, JsonWriter* json) {
  json->Key("plate");
  if (!scene.has_physical_plate) {
    json->Null();
    return;
  }
  json->BeginObject();
  json->Field("a", scene.length);
  json->Field("b", scene.width);
  json->Field("h", scene.thickness);
  json->Field("E", scene.youngs_modulus);
  json->Field("rho", scene.density);
  json->Field("D", scene.FlexuralRigidity());
  json->EndObject();
}

}  // namespace

void WriteSceneJson(const Scene& scene, JsonWriter* json) {
  json->Key("scene");
  json->BeginObject();
  json->Field("kind", ToString(scene.kind));
  json->Field("c", scene.model.aspect_ratio);
  json->Field("nu", scene.model.poisson_ratio);
  // docs/model.md 2: r = R / a enters only the rotation's prestress.
  json->Field("r",
              scene.kind == SceneKind::kRotation ? std::optional<double>(scene.model.hub_radius_ratio) : std::nullopt);
  json->Key("load_name");
  NameOrNull(scene, scene.LoadName(), json);
  json->Field("load", scene.load);
  json->Field("physical", scene.has_physical_plate);
  json->Key("physical_load_name");
  NameOrNull(scene, scene.PhysicalLoadName(), json);
  json->Key("physical_load_unit");
  NameOrNull(scene, scene.PhysicalLoadUnit(), json);
  // NaN without a physical plate: the writer makes it null (io/json_writer.h).
  json->Field("physical_load", scene.PhysicalLoad(scene.load));
  WritePhysicalPlate(scene, json);
  json->Field("R", scene.has_physical_hub ? std::optional<double>(scene.hub_radius) : std::nullopt);
  json->EndObject();
}

void WriteDiscretizationJson(PlateModelKind model, const RitzSettings& ritz, int size, JsonWriter* json) {
  json->Key("discretization");
  json->BeginObject();
  json->Field("model", ToString(model));
  json->Field("model_description", DescribeModel(model));
  json->Field("basis", ToString(ritz.basis));
  json->Field("nx", ritz.nx);
  json->Field("ny", ritz.ny);
  json->Field("symmetry", ToString(ritz.symmetry));
  json->Key("size");
  if (size > 0) {
    json->Integer(size);
  } else {
    json->Null();
  }
  json->EndObject();
}

}  // namespace platebif

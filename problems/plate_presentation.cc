#include "problems/plate_presentation.h"

namespace platebif {

DiagramPresentation MakePlatePresentation(const Scene& scene, int frequency_count) {
  DiagramPresentation presentation;
  presentation.parameter_name = scene.LoadName();
  presentation.physical_parameter_name = scene.PhysicalLoadName();
  presentation.physical_parameter_unit = scene.PhysicalLoadUnit();
  presentation.observable_column = "tip";
  presentation.physical_observable_column = "tip_m";
  if (scene.has_physical_plate) {
    presentation.physical_parameter = [scene](double lambda) { return scene.PhysicalLoad(lambda); };
    presentation.physical_observable = [scene](double tip) { return scene.TipMetres(tip); };
    presentation.frequency_hz = [scene](double varpi) { return scene.FrequencyHz(varpi); };
  }
  presentation.frequency_count = frequency_count;
  presentation.reference_name = "one_mode_estimate";
  presentation.reference_critical_value = scene.OneModeCriticalLoad();
  return presentation;
}

}  // namespace platebif

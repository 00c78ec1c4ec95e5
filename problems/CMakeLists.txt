# Layer problems: the plate model on a moving hub (docs/model.md): bases, energies, systems, modes, shapes.
# May include: io, core, continuation, problems (cmake/CheckLayers.cmake); links the layers it uses.
platebif_add_layer(platebif_problems PRECOMPILED numerics
  SOURCES
    corner_enrichment.cc
    plate_basis.cc
    plate_model.cc
    plate_observables.cc
    plate_pencil_family.cc
    plate_presentation.cc
    plate_system.cc
    post_buckled_state.cc
    scene.cc
    scene_kind.cc
    shape_field.cc
    trivial_state_modes.cc
    williams_corner.cc
    corner_enrichment.h
    plate_basis.h
    plate_model.h
    plate_observables.h
    plate_pencil_family.h
    plate_presentation.h
    plate_system.h
    post_buckled_state.h
    scene.h
    scene_kind.h
    shape_field.h
    trivial_state_modes.h
    williams_corner.h
  PUBLIC_DEPS
    platebif_continuation
    platebif_core
    Eigen3::Eigen
  PRIVATE_DEPS
    platebif_io
)

# Layer studies: discretization choice, refinement error estimates, convergence studies, softening threshold.
# May include: io, core, continuation, problems, settings, studies (cmake/CheckLayers.cmake); links the layers it uses.
platebif_add_layer(platebif_studies PRECOMPILED options
  SOURCES
    buckled_state_estimate.cc
    diagram_state_errors.cc
    trivial_branch_estimate.cc
    convergence_study.cc
    discretization_choice.cc
    estimated_modes.cc
    locus_study.cc
    refinement_error.cc
    root_layer_series.cc
    softening_threshold.cc
    campbell_crossing.cc
    trace_discretization.cc
    buckled_state_estimate.h
    diagram_state_errors.h
    trivial_branch_estimate.h
    convergence_study.h
    discretization_choice.h
    estimated_modes.h
    locus_study.h
    refinement_error.h
    root_layer_series.h
    softening_threshold.h
    campbell_crossing.h
    trace_discretization.h
  PUBLIC_DEPS
    platebif_settings
    platebif_problems
    platebif_continuation
    platebif_core
    platebif_io
  PRIVATE_DEPS
    Eigen3::Eigen
)

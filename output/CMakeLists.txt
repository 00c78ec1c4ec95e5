# Layer output: diagram and shape files, their readers, plot scripts.
# May include: io, core, continuation, problems, settings, studies, output (cmake/CheckLayers.cmake); links the layers it uses.
platebif_add_layer(platebif_output PRECOMPILED options
  SOURCES
    diagram_files.cc
    locus_plot_script.cc
    mode_tracking.cc
    plot_script.cc
    scene_json.cc
    shape_files.cc
    shape_plot_script.cc
    shape_sets.cc
    sweep_table.cc
    diagram_files.h
    locus_plot_script.h
    mode_tracking.h
    plot_script.h
    scene_json.h
    shape_files.h
    shape_plot_script.h
    shape_sets.h
    sweep_table.h
  PUBLIC_DEPS
    platebif_settings
    platebif_problems
    platebif_continuation
    platebif_core
    platebif_io
    Eigen3::Eigen
)

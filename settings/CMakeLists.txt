# Layer settings: the option table, scene files and the plain settings structs of a run.
# May include: io, core, continuation, problems, settings (cmake/CheckLayers.cmake); links the layers it uses.
platebif_add_layer(platebif_settings PRECOMPILED options
  SOURCES
    option_registration.cc
    option_table.cc
    option_values.cc
    scene_file.cc
    scene_options.cc
    sweep_grid.cc
    tolerance_option.cc
    trace_options.cc
    trace_settings.cc
    accuracy_target.h
    option_registration.h
    option_table.h
    option_values.h
    scene_file.h
    scene_options.h
    sweep_grid.h
    tolerance_option.h
    trace_options.h
    trace_settings.h
  PUBLIC_DEPS
    platebif_problems
    platebif_continuation
    Boost::program_options
  PRIVATE_DEPS
    platebif_io
)
# The table's aggregate initializers leave OptionSpec's trailing members
# (symbol, range, default_note) at their defaults on purpose.
set_source_files_properties(option_table.cc PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)

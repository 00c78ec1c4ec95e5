# Layer cli: the platebif command: subcommands, reports, progress, signals.
# May include: io, core, continuation, problems, settings, studies, output, cli (cmake/CheckLayers.cmake); links the layers it uses.
platebif_add_layer(platebif_cli PRECOMPILED options
  SOURCES
    command_dispatch.cc
    command_io.cc
    converge_command.cc
    converge_report.cc
    gnuplot_runner.cc
    interrupt_signal.cc
    locus_command.cc
    modes_command.cc
    modes_report.cc
    option_parsing.cc
    plot_command.cc
    progress_reporter.cc
    shape_pictures.cc
    sweep_case_check.cc
    sweep_command.cc
    sweep_plan.cc
    sweep_runner.cc
    trace_command.cc
    command_dispatch.h
    command_io.h
    converge_command.h
    converge_report.h
    exit_codes.h
    gnuplot_runner.h
    interrupt_signal.h
    locus_command.h
    modes_command.h
    modes_report.h
    option_parsing.h
    plot_command.h
    progress_reporter.h
    shape_pictures.h
    sweep_case_check.h
    sweep_command.h
    sweep_plan.h
    sweep_runner.h
    trace_command.h
  PUBLIC_DEPS
    platebif_output
    platebif_studies
    platebif_settings
    platebif_problems
    platebif_continuation
    platebif_io
    Boost::program_options
  PRIVATE_DEPS
    platebif_core
)

# The executable: main.cc alone, over the cli layer.
add_executable(platebif main.cc)
target_compile_options(platebif PRIVATE ${PLATEBIF_WARNINGS})
target_link_libraries(platebif PRIVATE platebif_cli)

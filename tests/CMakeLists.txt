# One test binary per layer, linking only that layer (and so the layers below it).
# `cmake --build build --target platebif_tests` builds them all and the executable
# (the test command, scripts/run_tests.sh), not the benchmarks.
add_custom_target(platebif_tests)
platebif_add_tests(platebif_io_tests LAYER platebif_io
  io/atomic_file_test.cc
  io/edit_distance_test.cc
  io/ini_text_test.cc
  io/json_reader_test.cc
  io/message_text_test.cc
  io/number_text_test.cc
  io/report_format_test.cc
  io/strip_ode_reference_test.cc
  io/value_rule_test.cc
)
platebif_add_tests(platebif_core_tests LAYER platebif_core PRECOMPILED tests_numerics
  core/linalg/generalized_eigen_test.cc
  core/linalg/lanczos_largest_eigenvalues_test.cc
  core/linalg/lowest_eigenpairs_test.cc
  core/linalg/matrix_arena_test.cc
  core/linalg/symmetric_inertia_test.cc
  core/linalg/symmetric_rank_update_test.cc
  core/linalg/tridiagonal_eigenvalues_test.cc
  core/newton/kinsol_newton_test.cc
  core/ritz/bspline_family_test.cc
  core/ritz/enrichment_functions_test.cc
)
platebif_add_tests(platebif_continuation_tests LAYER platebif_continuation PRECOMPILED tests_numerics
  continuation/arclength_tangent_test.cc
  continuation/bifurcation_diagram_test.cc
  continuation/branch_file_name_test.cc
  continuation/segment_root_test.cc
  continuation/continuation_step_test.cc
  continuation/diagram_writer_test.cc
)
platebif_add_tests(platebif_problems_tests LAYER platebif_problems PRECOMPILED tests_numerics
  problems/bunch_kaufman_test.cc
  problems/corner_enrichment_test.cc
  problems/enriched_accuracy_test.cc
  problems/false_instability_test.cc
  problems/graded_basis_test.cc
  problems/numerical_failure_test.cc
  problems/plate_continuation_test.cc
  problems/plate_model_test.cc
  problems/post_buckled_state_test.cc
  problems/scene_test.cc
  problems/shape_field_test.cc
  problems/sum_factorized_quartic_test.cc
  problems/tip_graded_reference_test.cc
  problems/trivial_state_modes_test.cc
  problems/user_points_test.cc
  problems/williams_corner_test.cc
)
platebif_add_tests(platebif_settings_tests LAYER platebif_settings PRECOMPILED tests_options
  settings/extremes_test.cc
  settings/option_docs_test.cc
  settings/option_help_test.cc
  settings/scene_file_test.cc
  settings/sweep_grid_test.cc
)
platebif_add_tests(platebif_studies_tests LAYER platebif_studies PRECOMPILED tests_options
  studies/buckled_state_estimate_test.cc
  studies/convergence_study_test.cc
  studies/diagram_state_errors_test.cc
  studies/discretization_choice_test.cc
  studies/estimated_modes_test.cc
  studies/tip_graded_agreement_test.cc
  studies/interrupt_polling_test.cc
  studies/option_table_test.cc
  studies/pitchfork_locus_test.cc
  studies/refinement_error_test.cc
  studies/plate_root_layer_test.cc
  studies/rotating_strip_small_hub_test.cc
  studies/trace_discretization_test.cc
  studies/strip_ode_agreement_test.cc
  studies/trivial_branch_estimate_test.cc
  studies/aspect_extremes_accuracy_test.cc
  studies/campbell_crossing_test.cc
)
platebif_add_tests(platebif_output_tests LAYER platebif_output PRECOMPILED tests_options
  output/diagram_files_test.cc
  output/mode_tracking_test.cc
  output/plot_files_fuzz_corpus_test.cc
  output/plot_script_test.cc
  output/shape_files_test.cc
  output/shape_plot_script_test.cc
  output/sweep_table_test.cc
)
platebif_add_tests(platebif_cli_tests LAYER platebif_cli PRECOMPILED tests_options
  cli/command_dispatch_test.cc
  cli/converge_cli_test.cc
  cli/default_accuracy_cli_test.cc
  cli/exit_code_table_test.cc
  cli/expected_output_test.cc
  cli/hostile_input_test.cc
  cli/install_cli_test.cc
  cli/locus_cli_test.cc
  cli/modes_cli_test.cc
  cli/narrow_plate_estimate_test.cc
  cli/plot_cli_test.cc
  cli/progress_cli_test.cc
  cli/readme_walkthrough_test.cc
  cli/reliability_cli_test.cc
  cli/scene_file_errors_test.cc
  cli/shapes_cli_test.cc
  cli/shipped_scene_accuracy_cli_test.cc
  cli/signal_phases_test.cc
  cli/sweep_cli_test.cc
  cli/trace_cli_test.cc
)

# compare/: per-run analysis of result.json files, campaigns (child processes of the
# cellbreak executable) and the validation report. Links no solver: it reads result
# files through meshes' result_io.
add_library(cellbreak_compare
  src/branch_frame.cpp
  src/anisotropy_tensors.cpp
  src/micro_stress_model.cpp
  src/weibull_fit.cpp
  src/weibull_bootstrap.cpp
  src/critical_angle.cpp
  src/run_analysis.cpp
  src/campaign_file.cpp
  src/campaign_presets.cpp
  src/campaign_subsets.cpp
  src/campaign_layout.cpp
  src/campaign_runner.cpp
  src/child_process.cpp
  src/progress_display.cpp
  src/campaign_analysis.cpp
  src/campaign_curves.cpp
  src/campaign_verdicts.cpp
  src/limit_referee.cpp
  src/path_spread.cpp
  src/strength_causes.cpp
  src/sample_headline.cpp
  src/rigid_limit.cpp
  src/paper_observations.cpp
  src/reproduction_table.cpp
  src/summary_json.cpp
  src/summary_check.cpp
  src/pair_comparison.cpp
  src/gnuplot_figure.cpp
  src/crack_pattern_svg.cpp
  src/crack_states.cpp
  src/paraview_script.cpp
  src/force_curves.cpp
  src/report_figures.cpp
  src/report_tables.cpp
  src/report_path_spread.cpp
  src/report_sample_tables.cpp
  src/report_writer.cpp
  src/results_page.cpp
  src/run_table_csv.cpp
)
target_include_directories(cellbreak_compare PUBLIC include PRIVATE src)
target_link_libraries(cellbreak_compare PUBLIC cellbreak_meshes nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
cellbreak_warnings(cellbreak_compare)

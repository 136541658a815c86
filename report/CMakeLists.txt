# bicopter_report: the paper's experiments run in-process, the run directories they leave, the
# pass/miss against the targets, and the reproduce and compare reports (Markdown, HTML, SVG,
# summary.json). The command line (apps/bicopter) only parses options and calls it.
find_package(tomlplusplus REQUIRED)

add_library(bicopter_report STATIC
  src/experiment.cpp
  src/suite.cpp
  src/targets.cpp
  src/paper_results.cpp
  src/svg_chart.cpp
  src/document.cpp
  src/suite_run.cpp
  src/tuning_record.cpp
  src/tuning_ranking.cpp
  src/goals_section.cpp
  src/report.cpp
  src/estimator_section.cpp
  src/forced_readings.cpp
  src/reproduction.cpp
  src/design_section.cpp
  src/bench_model.cpp
  src/bench_tuning.cpp
  src/report_command.cpp
  src/exit_code.cpp)
add_library(bicopter::report ALIAS bicopter_report)
target_include_directories(bicopter_report PUBLIC include)
target_link_libraries(bicopter_report PUBLIC bicopter::sim tomlplusplus::tomlplusplus
                                      PRIVATE bicopter::design bicopter::tune project_warnings)
target_compile_definitions(bicopter_report PRIVATE
  BICOPTER_GIT_REVISION="${BICOPTER_GIT_REVISION}" BICOPTER_VERSION="${PROJECT_VERSION}")

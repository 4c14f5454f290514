# The `lnslab` command line: the only place with files, clocks and terminals.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)

# `lnslab eval` and `lnslab report` without their command-line parsing, for the tests too:
# plans, cells, child processes, the SQLite database, Slurm, the report's tables and summary.
add_library(lnslab_eval STATIC
  file_io.cpp
  eval/cell_pool.cpp
  eval/cell_run.cpp
  eval/cell_status.cpp
  eval/cells.cpp
  eval/child_process.cpp
  eval/command_output.cpp
  eval/local_runner.cpp
  eval/number_text.cpp
  eval/plan.cpp
  eval/plan_estimate.cpp
  eval/progress_bar.cpp
  eval/result_db.cpp
  eval/run_lock.cpp
  eval/slurm_collect.cpp
  eval/slurm_submit.cpp
  eval/slurm_task.cpp
  eval/stop_signals.cpp
  eval/timestamps.cpp
  report/report_input.cpp
  report/report_model.cpp
  report/report_writers.cpp
)
target_include_directories(lnslab_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lnslab_eval PUBLIC lnslab_core nlohmann_json::nlohmann_json SQLite::SQLite3 PRIVATE lnslab_warnings)

find_package(dlib CONFIG REQUIRED)

# The ranking SVM trainer (dlib), shared by `lnslab train svm` and the tests.
add_library(lnslab_svm_trainer STATIC svm_trainer.cpp)
target_link_libraries(lnslab_svm_trainer PRIVATE lnslab_warnings dlib::dlib)
target_include_directories(lnslab_svm_trainer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(lnslab
  main.cpp
  iteration_log.cpp
  progress_line.cpp
  solve_report.cpp
  gen_command.cpp
  solve_command.cpp
  eval_command.cpp
  report_command.cpp
  train_command.cpp
)
# Trained models shipped with the project, for learned strategies given no --model.
target_link_libraries(lnslab PRIVATE lnslab_eval lnslab_core lnslab_svm_trainer lnslab_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(lnslab PRIVATE LNSLAB_DEFAULT_MAPS="${LNSLAB_MAPS}"
                                          LNSLAB_DEFAULT_MODELS="${CMAKE_SOURCE_DIR}/maps/models"
                                          LNSLAB_FIGURES_SCRIPT="${CMAKE_SOURCE_DIR}/scripts/report_figures.py")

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

# Neural-LNS training data (`lnslab collect`, `lnslab train nns`), with or without LibTorch.
add_library(lnslab_nns_data STATIC nns/nns_dataset.cpp)
target_include_directories(lnslab_nns_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lnslab_nns_data PUBLIC lnslab_core lnslab_eval PRIVATE lnslab_warnings)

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
  collect_command.cpp
  nns_train_command.cpp
  torch_plugin.cpp
)
# Trained models shipped with the project, for learned strategies given no --model.
target_link_libraries(lnslab PRIVATE lnslab_eval lnslab_nns_data lnslab_core lnslab_svm_trainer lnslab_warnings CLI11::CLI11 nlohmann_json::nlohmann_json
                                     ${CMAKE_DL_LIBS})
target_compile_definitions(lnslab PRIVATE LNSLAB_DEFAULT_MAPS="${LNSLAB_MAPS}"
                                          LNSLAB_DEFAULT_MODELS="${CMAKE_SOURCE_DIR}/maps/models"
                                          LNSLAB_FIGURES_SCRIPT="${CMAKE_SOURCE_DIR}/scripts/report_figures.py")

# Neural-LNS's network and its LibTorch runtime, for the plugin and the tests.
if(LNSLAB_TORCH)
  file(GLOB LNSLAB_TORCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nns/*.cpp)
  # The dataset file needs no LibTorch (`lnslab collect` works without it): lnslab_nns_data.
  # The plugin's own parts (its entry point and `train nns`) are the plugin's alone.
  set(LNSLAB_TORCH_PLUGIN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/nns/torch_plugin_entry.cpp ${CMAKE_CURRENT_SOURCE_DIR}/nns/nns_train_run.cpp)
  list(REMOVE_ITEM LNSLAB_TORCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/nns/nns_dataset.cpp ${LNSLAB_TORCH_PLUGIN_SOURCES})
  add_library(lnslab_torch STATIC ${LNSLAB_TORCH_SOURCES})
  target_include_directories(lnslab_torch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lnslab_torch PUBLIC lnslab_core ${TORCH_LIBRARIES} PRIVATE lnslab_warnings)
  target_link_libraries(lnslab_torch PUBLIC lnslab_nns_data)

  # liblnslab_torch_plugin.so, which lnslab loads when a command needs LibTorch (torch_plugin.hpp).
  # It exports its entry point only; the static libraries in it stay private to it.
  add_library(lnslab_torch_plugin MODULE ${LNSLAB_TORCH_PLUGIN_SOURCES} progress_line.cpp)
  set_target_properties(lnslab_torch_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(lnslab_torch_plugin PRIVATE lnslab_torch lnslab_warnings)
  target_link_options(lnslab_torch_plugin PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
  target_compile_definitions(lnslab PRIVATE LNSLAB_TORCH_PLUGIN_PATH="$<TARGET_FILE:lnslab_torch_plugin>")
  add_dependencies(lnslab lnslab_torch_plugin)
endif()

# The `lnslab` command line: the only place with files, clocks and terminals.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(dlib CONFIG REQUIRED)

# The ranking SVM trainer (dlib), shared by `lnslab train svm` and the tests.
add_library(lnslab_svm_trainer STATIC svm_trainer.cpp)
target_link_libraries(lnslab_svm_trainer PRIVATE lnslab_warnings dlib::dlib)
target_include_directories(lnslab_svm_trainer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(lnslab
  main.cpp
  file_io.cpp
  iteration_log.cpp
  progress_line.cpp
  solve_report.cpp
  gen_command.cpp
  solve_command.cpp
  train_command.cpp
)
# Trained models shipped with the project, for learned strategies given no --model.
target_compile_definitions(lnslab PRIVATE LNSLAB_DEFAULT_MODELS="${CMAKE_SOURCE_DIR}/maps/models")
target_link_libraries(lnslab PRIVATE lnslab_core lnslab_svm_trainer lnslab_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)

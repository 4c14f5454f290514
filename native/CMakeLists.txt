# The `lnslab` command line: the only place with files, clocks and terminals.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

add_executable(lnslab
  main.cpp
  file_io.cpp
  iteration_log.cpp
  progress_line.cpp
  solve_report.cpp
  gen_command.cpp
  solve_command.cpp
)
target_link_libraries(lnslab PRIVATE lnslab_core lnslab_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)

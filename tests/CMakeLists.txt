# The determinism check runs in both builds: its pinned hash proves native and WebAssembly agree.
# Its learned strategies' tiny models are compiled in (the wasm build reads no files).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/check-svm.json LNSLAB_CHECK_SVM_MODEL)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/check-ori-svm.json LNSLAB_CHECK_ORI_SVM_MODEL)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/check-svm.json data/check-ori-svm.json)
configure_file(check_models.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/check_models.hpp @ONLY)
add_executable(lnslab_determinism_check determinism_check.cpp)
target_include_directories(lnslab_determinism_check PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(lnslab_determinism_check PRIVATE lnslab_core lnslab_warnings)
add_test(NAME determinism_check COMMAND lnslab_determinism_check)

if(EMSCRIPTEN)
  return()
endif()

# Every initial solver x replan solver x strategy x acceptance on random instances, validated.
add_executable(lnslab_soak soak_test.cpp test_support.cpp)
target_compile_definitions(lnslab_soak PRIVATE LNSLAB_DEFAULT_MAPS="${LNSLAB_MAPS}")
target_link_libraries(lnslab_soak PRIVATE lnslab_core lnslab_warnings)
add_test(NAME soak COMMAND lnslab_soak)

find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(lnslab_tests
  colliding_scenes.cpp
  bandit_test.cpp
  candidates_test.cpp
  collision_table_test.cpp
  conflicts_test.cpp
  distance_table_test.cpp
  eecbs_test.cpp
  generators_test.cpp
  joint_optimal.cpp
  lacam2_test.cpp
  lns_fixture.cpp
  lns_test.cpp
  lns2_test.cpp
  map_format_test.cpp
  metrics_test.cpp
  neighborhood_test.cpp
  nns_test.cpp
  parameters_test.cpp
  path_table_test.cpp
  paths_format_test.cpp
  pbs_test.cpp
  prioritized_planning_test.cpp
  prioritized_replanner_test.cpp
  rng_test.cpp
  cpu_clock_test.cpp
  scenario_format_test.cpp
  session_test.cpp
  sipp_open_list_test.cpp
  sipp_test.cpp
  soft_sipp_test.cpp
  space_time_astar.cpp
  svm_test.cpp
  svm_trainer_test.cpp
  random_scenes.cpp
  validator_test.cpp
  test_support.cpp
)
target_link_libraries(lnslab_tests PRIVATE lnslab_core lnslab_svm_trainer lnslab_warnings GTest::gtest_main)
# steady_clock.hpp from native/; the core's private headers, whose internals the tests check.
target_include_directories(lnslab_tests PRIVATE ${CMAKE_SOURCE_DIR}/native ${CMAKE_SOURCE_DIR}/core/src)
target_compile_definitions(lnslab_tests PRIVATE LNSLAB_DEFAULT_MAPS="${LNSLAB_MAPS}")
gtest_discover_tests(lnslab_tests DISCOVERY_TIMEOUT 60)

# The third argument says whether the binary has sanitizers (which cannot run under `ulimit -v`).
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:lnslab> ${CMAKE_SOURCE_DIR}/maps
         $<IF:$<BOOL:${LNSLAB_SANITIZE}>,sanitized,plain>)

# lnslab eval and lnslab report: plans and cells, runs of the real binary (kills included), the
# database, Slurm tasks run by hand, the report on a synthetic database.
add_executable(lnslab_eval_tests
  eval/eval_support.cpp
  eval/plan_test.cpp
  eval/report_test.cpp
  eval/run_test.cpp
  eval/slurm_task_test.cpp
  test_support.cpp
)
target_link_libraries(lnslab_eval_tests PRIVATE lnslab_eval lnslab_warnings GTest::gtest_main)
target_include_directories(lnslab_eval_tests PRIVATE ${CMAKE_SOURCE_DIR}/native ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lnslab_eval_tests PRIVATE LNSLAB_CLI="$<TARGET_FILE:lnslab>" LNSLAB_BUNDLED_MAPS="${CMAKE_SOURCE_DIR}/maps"
                           LNSLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LNSLAB_DEFAULT_MAPS="${LNSLAB_MAPS}" $<$<BOOL:${LNSLAB_SANITIZE}>:LNSLAB_SANITIZED>)
add_dependencies(lnslab_eval_tests lnslab)
gtest_discover_tests(lnslab_eval_tests DISCOVERY_TIMEOUT 60)

# A real single-node Slurm (root only; says why when skipped).
add_test(NAME slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:lnslab> ${CMAKE_SOURCE_DIR} ${LNSLAB_SANITIZE})
set_tests_properties(slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# The Neural-LNS network, its weights files and the LibTorch runtime (only with LibTorch).
if(LNSLAB_TORCH)
  add_executable(lnslab_nns_tests nns_network_test.cpp test_support.cpp)
  target_link_libraries(lnslab_nns_tests PRIVATE lnslab_torch lnslab_core lnslab_warnings GTest::gtest_main)
  target_compile_definitions(lnslab_nns_tests PRIVATE LNSLAB_DEFAULT_MAPS="${LNSLAB_MAPS}")
  gtest_discover_tests(lnslab_nns_tests DISCOVERY_TIMEOUT 60)
endif()

# Neural-LNS data and its commands with the real binary: the dataset file, `lnslab collect`, and
# with LibTorch the trainer, `lnslab train nns` and `lnslab solve --strategy nns`.
add_executable(lnslab_nns_command_tests nns_dataset_test.cpp nns_commands_test.cpp eval/eval_support.cpp test_support.cpp)
target_link_libraries(lnslab_nns_command_tests PRIVATE lnslab_nns_data lnslab_eval lnslab_warnings GTest::gtest_main)
target_include_directories(lnslab_nns_command_tests PRIVATE ${CMAKE_SOURCE_DIR}/native ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lnslab_nns_command_tests PRIVATE LNSLAB_CLI="$<TARGET_FILE:lnslab>" LNSLAB_BUNDLED_MAPS="${CMAKE_SOURCE_DIR}/maps"
                           LNSLAB_DEFAULT_MAPS="${LNSLAB_MAPS}" $<$<BOOL:${LNSLAB_SANITIZE}>:LNSLAB_SANITIZED>)
if(LNSLAB_TORCH)
  target_sources(lnslab_nns_command_tests PRIVATE nns_trainer_test.cpp)
  target_link_libraries(lnslab_nns_command_tests PRIVATE lnslab_torch)
  target_compile_definitions(lnslab_nns_command_tests PRIVATE LNSLAB_HAS_TORCH=1)
endif()
add_dependencies(lnslab_nns_command_tests lnslab)
gtest_discover_tests(lnslab_nns_command_tests DISCOVERY_TIMEOUT 60)

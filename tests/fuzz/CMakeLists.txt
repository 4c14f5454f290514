# libFuzzer targets (clang only): the map, scenario and paths parsers and a Session on fuzzed
# small instances. Built by the `fuzz` preset, run by `make fuzz` and `make test-fuzz`.
foreach(target map scenario paths session)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE lnslab_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# Learned strategies get the tests' handmade model.
target_sources(fuzz_session PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../test_support.cpp)
target_include_directories(fuzz_session PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(fuzz_session PRIVATE LNSLAB_DEFAULT_MAPS="${LNSLAB_MAPS}")

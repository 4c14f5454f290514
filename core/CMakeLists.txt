# The portable core: no platform code, no I/O, no threads, no globals.
add_library(lnslab_core STATIC
  src/agent_set.cpp
  src/collision_graph.cpp
  src/collision_table.cpp
  src/conflicts.cpp
  src/distance_table.cpp
  src/generators.cpp
  src/grid.cpp
  src/initial_solver.cpp
  src/instance.cpp
  src/lacam2.cpp
  src/lns.cpp
  src/lns2.cpp
  src/lns2_neighborhoods.cpp
  src/map_format.cpp
  src/metrics.cpp
  src/neighborhood/adaptive.cpp
  src/neighborhood/intersection.cpp
  src/neighborhood/random_agents.cpp
  src/neighborhood/random_walk.cpp
  src/neighborhood/random_walk_prob.cpp
  src/neighborhood/shortcut_walk.cpp
  src/neighborhood/strategy.cpp
  src/path.cpp
  src/pbs_replanner.cpp
  src/path_table.cpp
  src/paths_format.cpp
  src/pibt.cpp
  src/prioritized_planning.cpp
  src/prioritized_replanner.cpp
  src/priority_graph.cpp
  src/rng.cpp
  src/scenario_format.cpp
  src/scenes.cpp
  src/session.cpp
  src/sipp.cpp
  src/soft_sipp.cpp
  src/space_time_astar.cpp
  src/space_time_index.cpp
  src/text_lines.cpp
  src/validator.cpp
)
target_include_directories(lnslab_core PUBLIC include)
target_compile_features(lnslab_core PUBLIC cxx_std_20)
target_link_libraries(lnslab_core PRIVATE lnslab_warnings)

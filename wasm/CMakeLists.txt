# WebAssembly targets. The core itself is checked by tests/determinism_check (added in tests/);
# here the Embind module for the web page: lnslab.mjs (an ES module factory) + lnslab.wasm.
add_executable(lnslab_web bindings.cpp)
target_link_libraries(lnslab_web PRIVATE lnslab_core lnslab_warnings)
set_target_properties(lnslab_web PROPERTIES OUTPUT_NAME lnslab SUFFIX ".mjs")
# web,worker: the page runs the module in a Web Worker; Node tests pass `wasmBinary` themselves.
# Up to 4 GB of memory: distance tables of large maps with many agents need more than 2 GB.
target_link_options(lnslab_web PRIVATE
  --bind -O3
  -sENVIRONMENT=web,worker -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createLnslab
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=33554432 -sMAXIMUM_MEMORY=4GB
  -sFILESYSTEM=0)

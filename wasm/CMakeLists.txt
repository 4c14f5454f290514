# WebAssembly targets. The core itself is checked by tests/determinism_check; the Embind module
# for the web page joins here.

cmake_minimum_required(VERSION 3.22)
project(lnslab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LNSLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LNSLAB_FUZZ "Build only the core and the libFuzzer targets (clang), with ASan and UBSan" OFF)
# LibTorch (Debian's libtorch-dev) for Neural-LNS in the native command line. Off where it cannot
# work: libtorch is not built with sanitizers, and wasm has no LibTorch.
option(LNSLAB_TORCH "Build Neural-LNS (LibTorch) as the native lnslab's plugin" ON)
if(EMSCRIPTEN OR LNSLAB_FUZZ OR LNSLAB_SANITIZE)
  set(LNSLAB_TORCH OFF)
endif()
if(LNSLAB_TORCH)
  # Debian installs TorchConfig.cmake in /usr/lib/<triplet>/cmake/Torch, on the default path.
  find_package(Torch REQUIRED)
  # LibTorch is a plugin (native/torch_plugin.hpp), a shared object holding the core too: code is
  # position independent, without semantic interposition so that it optimises as in an executable.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()
set(LNSLAB_MAPS "${CMAKE_SOURCE_DIR}/../shared/maps" CACHE PATH
    "Folder with the MovingAI benchmark maps and scenarios (overridden at run time by LNSLAB_MAPS)")

add_library(lnslab_warnings INTERFACE)
target_compile_options(lnslab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
  target_compile_options(lnslab_warnings INTERFACE -Wno-restrict)
endif()
if(LNSLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(LNSLAB_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

enable_testing()
add_subdirectory(core)
add_subdirectory(tests)
if(EMSCRIPTEN)
  add_subdirectory(wasm)
else()
  add_subdirectory(native)
  add_subdirectory(bench)
endif()

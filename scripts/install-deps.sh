#!/usr/bin/env bash
# Installs the Debian packages lnslab needs, only those missing.
#   scripts/install-deps.sh native   compiler, CMake, CLI11, JSON, SQLite, GoogleTest, Google
#                                    Benchmark, dlib, LibTorch with OpenBLAS (Debian's LibTorch calls the
#                                    system BLAS; the reference BLAS is 2-5x slower), matplotlib (the whole native build:
#                                    `make demo`, `make bench`, `lnslab eval` and `lnslab report`)
#   scripts/install-deps.sh slurm    Slurm and munge (`lnslab eval --slurm` on this machine, and
#                                    its test: scripts/slurm-local.sh)
#   scripts/install-deps.sh fuzz     native plus clang (libFuzzer, `make fuzz`)
#   scripts/install-deps.sh all      all of the above, Emscripten, Node.js and Chromium (`make test`)
set -euo pipefail

profile="${1:-all}"
native=(g++ cmake ninja-build make libcli11-dev nlohmann-json3-dev libsqlite3-dev libgtest-dev libbenchmark-dev libdlib-dev libtorch-dev libopenblas0-serial python3-matplotlib)
slurm=(slurm-wlm munge)
packages=("${native[@]}")
if [ "$profile" = slurm ]; then
  packages=("${slurm[@]}")
elif [ "$profile" = fuzz ]; then
  packages+=(clang)
elif [ "$profile" = all ]; then
  packages+=("${slurm[@]}" clang emscripten chromium)
  # Node.js runs the wasm tests; keep an existing installation (e.g. from NodeSource).
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
elif [ "$profile" != native ]; then
  echo "usage: $0 [native|slurm|fuzz|all]" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "Installing: ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
    echo "error: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

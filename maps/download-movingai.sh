#!/usr/bin/env bash
# Downloads the full MovingAI MAPF benchmark (maps and random/even scenarios) for your own use.
# lnslab never downloads anything by itself; run this when you want the whole suite.
#   maps/download-movingai.sh [target folder]      (default: maps/movingai)
# Then point lnslab's tests, benchmarks and `make web` at it: export LNSLAB_MAPS=<target folder>
set -euo pipefail
target="${1:-$(cd "$(dirname "$0")" && pwd)/movingai}"
base="https://movingai.com/benchmarks/mapf"
mkdir -p "$target"
cd "$target"
for archive in mapf-map.zip mapf-scen-random.zip mapf-scen-even.zip; do
  if [ ! -f "$archive" ]; then
    echo "downloading $base/$archive"
    curl -fL --retry 3 -o "$archive.part" "$base/$archive"
    mv "$archive.part" "$archive"
  fi
  unzip -qo "$archive"
done
# Flatten to one folder of <map>.map and <map>-random-<n>.scen, the layout lnslab reads.
find . -mindepth 2 -type f \( -name '*.map' -o -name '*.scen' \) -exec mv -f {} . \;
find . -mindepth 1 -type d -empty -delete
echo "MovingAI benchmark in $target ($(ls ./*.map | wc -l) maps). Use: export LNSLAB_MAPS=$target"

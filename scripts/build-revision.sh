#!/usr/bin/env bash
# Builds the lnslab CLI of revision REV (Release) under DIR and prints the binary's path; the
# revision's source is checked out in a temporary worktree, removed again once built. Used by the
# scripts that time this build against a previous one.
#   scripts/build-revision.sh REV DIR
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rev="$1"
dir="$2"
git -C "$root" worktree add --detach "$dir/src" "$rev" >/dev/null 2>&1
trap 'git -C "$root" worktree remove --force "$dir/src" >/dev/null 2>&1 || true' EXIT
cmake -S "$dir/src" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$dir/build" --target lnslab >/dev/null
echo "$dir/build/native/lnslab"

#!/usr/bin/env bash
# clang-format check and clang-tidy over the project's own sources (not run by CI: it is slow on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ -f build/release/compile_commands.json ]] || cmake --preset release >/dev/null
mapfile -t files < <(git ls-files '*.hpp' '*.cpp')
clang-format --dry-run --Werror "${files[@]}"
mapfile -t sources < <(git ls-files 'src/*.cpp' 'tools/*.cpp' 'bench/*.cpp')
clang-tidy -p build/release --quiet "${sources[@]}"

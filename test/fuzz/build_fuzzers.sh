#!/usr/bin/env bash
# ctest's fuzz_build (the fixture of every fuzz_* run): configures and builds test/fuzz's own
# project with clang-14 into BUILD_DIR. Exits 77 (skipped, with the reason) where clang-14 or
# libFuzzer is missing; scripts/bootstrap.sh installs both, so CI builds and runs the fuzzers.
set -euo pipefail
source_dir=$1
build_dir=$2

if ! command -v clang++-14 >/dev/null; then
  echo "fuzz_build skipped: clang++-14 is not installed (Debian's clang-14; scripts/bootstrap.sh installs it)"
  exit 77
fi
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' \
  >"$probe/probe.cpp"
if ! clang++-14 -fsanitize=fuzzer "$probe/probe.cpp" -o "$probe/probe" 2>"$probe/err"; then
  echo "fuzz_build skipped: clang-14 cannot link a libFuzzer target (Debian's libfuzzer-14-dev):"
  cat "$probe/err"
  exit 77
fi

start=$(date +%s)
if [[ ! -f $build_dir/CMakeCache.txt ]]; then
  # CXX for this project only: the enclosing build's compiler stays what it is.
  CXX=clang++-14 cmake -S "$source_dir/test/fuzz" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
cmake --build "$build_dir" -j2
echo "fuzz_build: $(($(date +%s) - start)) s"

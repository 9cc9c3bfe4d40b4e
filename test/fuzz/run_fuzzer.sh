#!/usr/bin/env bash
# One fuzz target for a bounded time (ctest's fuzz_<target>; docs/fuzzing.md). Usage:
#   run_fuzzer.sh FUZZER SEED_DIR WORK_DIR SECONDS [MORE_CORPUS_DIR...]
# The run starts from the committed seeds (SEED_DIR, never written), the seeds the target's
# encoders write now, and any further folders; what it finds goes to WORK_DIR/corpus, a crash's
# input to WORK_DIR/artifacts. Any crash, sanitizer report or broken invariant fails the test.
set -euo pipefail
fuzzer=$1
seeds=$2
work=$3
seconds=$4
shift 4

if [[ ! -x $fuzzer ]]; then
  echo "skipped: $fuzzer was not built (fuzz_build skipped: clang-14 or libfuzzer-14-dev missing)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work/corpus" "$work/seeds-now" "$work/artifacts"
TELEOP_FUZZ_WRITE_SEEDS="$work/seeds-now" "$fuzzer"
if ! diff -rq "$seeds" "$work/seeds-now" >/dev/null; then
  # Not a failure: an encoder that changed on purpose changes its seeds; the run uses both.
  echo "note: $seeds differs from what the encoders write now; renew it (docs/fuzzing.md):"
  diff -rq "$seeds" "$work/seeds-now" || true
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
status=0
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$work/corpus" "$seeds" "$work/seeds-now" "$@" \
  >"$work/fuzz.log" 2>&1 || status=$?
grep -E '^#[0-9]+ +(INITED|DONE)|^stat::(number_of_executed_units|peak_rss_mb)' "$work/fuzz.log" || true
if ((status != 0)) || grep -qE 'ERROR: (Address|Leak|Undefined)Sanitizer|runtime error:' "$work/fuzz.log"; then
  echo "FAILED (exit $status); the input is in $work/artifacts/:"
  ls -l "$work/artifacts/"
  tail -n 60 "$work/fuzz.log"
  exit 1
fi
echo "no crash, no sanitizer report, no broken invariant in ${seconds} s"

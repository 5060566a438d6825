#!/usr/bin/env bash
# Builds the parser fuzz targets with clang (tests/fuzz/clang/, libFuzzer + ASan +
# UBSan) in BUILD_DIR and runs each for a bounded time; fails on any crash, broken
# contract, hang, leak, out-of-memory or sanitizer report, printing the reproducer.
#   run_fuzz.sh BUILD_DIR [TARGET...]        (default: every target)
# Environment (defaults in brackets):
#   RAILWELD_FUZZ_SECONDS   seconds per target [60]
#   RAILWELD_FUZZ_JOBS      targets run at once [2]
#   RAILWELD_FUZZ_TIMEOUT   seconds one input may take before it counts as a hang [10]
#   RAILWELD_FUZZ_RSS_MB    memory limit per target, MB [2048]
# The corpus found so far is kept in BUILD_DIR/corpus/TARGET and reused next time;
# reproducers go to BUILD_DIR/artifacts/TARGET/.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
build=${1:?usage: run_fuzz.sh BUILD_DIR [TARGET...]}
shift
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(case_toml set_argument sweep_toml profile_csv weld_csv mesh_profiles)
seconds=${RAILWELD_FUZZ_SECONDS:-60}
jobs=${RAILWELD_FUZZ_JOBS:-2}
timeout=${RAILWELD_FUZZ_TIMEOUT:-10}
rss=${RAILWELD_FUZZ_RSS_MB:-2048}

cxx=$(command -v clang++ || true)
if [[ -z "$cxx" ]]; then
  echo "run_fuzz: clang++ not found (the fuzz targets need clang and libclang-rt-14-dev: scripts/install-deps.sh)" >&2
  exit 1
fi
mkdir -p "$build"
build=$(cd "$build" && pwd)
if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
    "$cxx" -x c++ -fsanitize=fuzzer,address,undefined - -o "$build/probe" 2>"$build/probe.log"; then
  echo "run_fuzz: $cxx cannot link a libFuzzer target (install libclang-rt-14-dev: scripts/install-deps.sh):" >&2
  cat "$build/probe.log" >&2
  exit 1
fi

echo "run_fuzz: building the fuzz targets in $build"
if ! cmake -S "$here/clang" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" >"$build/configure.log" 2>&1; then
  cat "$build/configure.log" >&2
  exit 1
fi
if ! cmake --build "$build" -j2 >"$build/build.log" 2>&1; then
  tail -n 60 "$build/build.log" >&2
  exit 1
fi

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"

# Runs one target; its log is BUILD/logs/TARGET.log.
run_one() {
  local t=$1 dict=()
  local corpus="$build/corpus/$t" artifacts="$build/artifacts/$t/" log="$build/logs/$t.log"
  mkdir -p "$corpus" "$artifacts" "$build/logs"
  case $t in case_toml | set_argument | sweep_toml) dict=(-dict="$build/seeds/schema.dict") ;; esac
  "$build/fuzz_$t" "$corpus" "$build/seeds/$t" "${dict[@]}" -max_total_time="$seconds" -timeout="$timeout" \
    -rss_limit_mb="$rss" -artifact_prefix="$artifacts" -print_final_stats=1 >"$log" 2>&1
}

pids=() names=()
for t in "${targets[@]}"; do
  if [[ ! -x "$build/fuzz_$t" ]]; then
    echo "run_fuzz: no target $t" >&2
    exit 1
  fi
  rm -rf "$build/artifacts/$t"
  while [[ $(jobs -rp | wc -l) -ge $jobs ]]; do wait -n; done
  echo "run_fuzz: $t for ${seconds} s"
  run_one "$t" &
  pids+=($!) names+=("$t")
done

failed=0
printf '%-14s %12s %8s %8s %8s %s\n' target executions exec/s cov ft result
for i in "${!pids[@]}"; do
  t=${names[$i]}
  wait "${pids[$i]}"
  rc=$?
  log="$build/logs/$t.log"
  # The last status line ("#N DONE cov: C ft: F corp: ... exec/s: E ...") and the final stats.
  status=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$status")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$status")
  artifacts=$(find "$build/artifacts/$t" -type f 2>/dev/null)
  if [[ $rc -eq 0 && -z "$artifacts" ]]; then
    result=ok
  else
    result="FAILED (exit $rc)"
    failed=1
  fi
  printf '%-14s %12s %8s %8s %8s %s\n' "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "$result"
  if [[ $result != ok ]]; then
    {
      echo "---- $t: the end of $log:"
      grep -v -E '^#[0-9]+|^INFO:|^stat::' "$log" | tail -n 40
      for a in $artifacts; do
        echo "reproducer: $a"
        echo "  rerun:    $build/fuzz_$t $a"
        echo "  keep it:  cp $a $here/regressions/$t/   (then fix; test_fuzz replays it)"
      done
    } >&2
  fi
done
exit $failed

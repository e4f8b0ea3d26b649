#!/usr/bin/env bash
# Runs the libFuzzer targets of a LUCENT_FUZZ build (make fuzz, make fuzz-ci).
#   tests/fuzz/run_fuzz.sh BUILD SECONDS [TARGET...]
# Each target runs for SECONDS (-max_total_time), all targets at once, each
# in one process. Under BUILD/fuzz/:
#   corpus/TARGET/    the growing corpus (kept between runs)
#   seeds/TARGET/     seeds made from the repository's files (make_corpus.py)
#   findings/TARGET/  crash-*, leak-*, timeout-*, oom-* reproducers
#   logs/TARGET.log   libFuzzer's output
# The hand-made seeds (tests/fuzz/seeds) and every kept finding
# (tests/fuzz/regressions) are read as extra corpus folders. Exit status 1
# when any target reported a finding (crash, leak, timeout, out of memory),
# each printed with its reproducer. Environment: FUZZ_NICE (nice level, 0),
# FUZZ_TIMEOUT (seconds per input, 25), FUZZ_RSS_MB (2048), FUZZ_ARGS (more
# libFuzzer flags).
set -uo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: $0 BUILD SECONDS [TARGET...]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
seconds=$2
shift 2
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=(fuzz_sdl fuzz_gltf fuzz_capi)
src=$(cd "$(dirname "$0")" && pwd)
work=$build/fuzz
mkdir -p "$work/logs"
python3 "$src/make_corpus.py" "$work/seeds" || exit 1

declare -A max_len=([fuzz_sdl]=16384 [fuzz_gltf]=65536 [fuzz_capi]=8192)
declare -A dict=([fuzz_sdl]="-dict=$src/sdl.dict" [fuzz_gltf]="-dict=$src/gltf.dict" [fuzz_capi]="")
pids=()
for t in "${targets[@]}"; do
  exe=$build/bin/$t
  [[ -x $exe ]] || { echo "run_fuzz: $exe is missing (build with LUCENT_FUZZ=ON)" >&2; exit 1; }
  mkdir -p "$work/corpus/$t" "$work/findings/$t" "$src/seeds/$t" "$src/regressions/$t"
  # shellcheck disable=SC2086  # FUZZ_ARGS and the dictionary are lists of flags
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    nice -n "${FUZZ_NICE:-0}" "$exe" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-25}" \
    -rss_limit_mb="${FUZZ_RSS_MB:-2048}" -max_len="${max_len[$t]:-16384}" ${dict[$t]:-} \
    -artifact_prefix="$work/findings/$t/" -print_final_stats=1 ${FUZZ_ARGS:-} \
    "$work/corpus/$t" "$work/seeds/$t" "$src/seeds/$t" "$src/regressions/$t" \
    > "$work/logs/$t.log" 2>&1 &
  pids+=($!)
  echo "run_fuzz: $t for ${seconds}s (pid $!, log $work/logs/$t.log)"
done

status=0
for i in "${!targets[@]}"; do
  t=${targets[$i]}
  wait "${pids[$i]}"
  rc=$?
  log=$work/logs/$t.log
  last=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
  execs=$(grep -oE 'stat::number_of_executed_units: [0-9]+' "$log" | tail -n 1 | grep -oE '[0-9]+$')
  echo "run_fuzz: $t exit $rc; executions ${execs:-?}; last status: ${last:-none}"
  if [[ $rc -ne 0 ]]; then
    status=1
    reason=$(grep -m 1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|==[0-9]+== ERROR|ALARM: working on the last Unit|out-of-memory' "$log")
    repro=$(grep -oE 'Test unit written to .*' "$log" | tail -n 1 | sed 's/Test unit written to //')
    echo "run_fuzz: FINDING in $t: ${reason:-exit status $rc}"
    echo "run_fuzz:   reproducer: ${repro:-(none written; see $log)}"
    echo "run_fuzz:   replay it: $build/bin/$t ${repro:-FILE}"
  fi
done
exit $status

#!/usr/bin/env bash
# Runs the libFuzzer harnesses of tests/fuzz under AddressSanitizer +
# UndefinedBehaviorSanitizer, one after the other (docs/design/reliability.md, "Fuzzing").
#   bash scripts/fuzz.sh [RUNS] [HARNESS...]
# RUNS executions per harness (default 1000000); HARNESS among scene robot
# teleop log measured cases sweep set mesh (default: all). Installs clang and
# libFuzzer if missing (install-deps.sh --fuzz), builds into build-fuzz/
# with clang, seeds build-fuzz/corpus/NAME from tests/fuzz/seeds/NAME.txt,
# and runs each harness with a 1 s hang limit and a 2 GB memory limit.
# A crash, hang or sanitizer report stops that harness and leaves its input
# in build-fuzz/artifacts/NAME/. The hang limit is wall time, and on a
# shared machine a niced run can get a tenth of a core for a second: a
# timeout's input is run again (three times, 10 s limit), and when it then
# finishes within 1 s, of wall time or of CPU time (less that of a run on an
# empty input: the process's own start), it is not a hang; it moves to artifacts/NAME/load/,
# is reported with its times, and the harness goes on with the executions
# left (at most FUZZ_RESUMES times, default 5). The summary of every harness (executions, their
# rate, the slowest, new corpus inputs, artifacts, and what the harness
# reports itself) is printed and kept in build-fuzz/report.txt.
# FUZZ_SECONDS=S bounds each harness to S seconds of wall time
# (libFuzzer's -max_total_time over all its legs), for a campaign that must
# end by a given time; the report then says how many executions fit.
# Exit status: 0 when no harness left an artifact outside load/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
runs=${1:-1000000}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(scene robot teleop log measured cases sweep set mesh)
limit_ms=1000
max_resumes=${FUZZ_RESUMES:-5}
seconds_cap=${FUZZ_SECONDS:-0}

bash scripts/install-deps.sh --fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVINESIM_FUZZ=ON -DVINESIM_SANITIZE=ON \
  -DVINESIM_BUILD_BENCH=OFF >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build build-fuzz -j"${VINESIM_JOBS:-2}" --target "${targets[@]}"

# cpu_ms FILE: CPU time [ms] (user + system, the reader children included) of one run of the harness on FILE.
cpu_ms() {
  local TIMEFORMAT='%3U %3S' t
  t=$( { time "$bin" -runs=1 -timeout=10 "$1" >/dev/null 2>&1; } 2>&1 )
  awk '{ printf "%d", ($1 + $2) * 1000 }' <<<"$t"
}
empty=$(mktemp)
trap 'rm -f "$empty"' EXIT
# final_stat NAME LOG: libFuzzer's final statistic NAME in LOG (0 when absent).
final_stat() { grep -o "stat::$1: *[0-9]*" "$2" | grep -o '[0-9]*$' | tail -1 || echo 0; }
# allocator_may_return_null: an allocation over a reader child's memory bound fails as glibc's would (scenes/isolated_call.h).
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1

report=build-fuzz/report.txt
: > "$report"
status=0
for h in "${harnesses[@]}"; do
  corpus=build-fuzz/corpus/$h
  artifacts=build-fuzz/artifacts/$h
  mkdir -p "$corpus" "$artifacts"
  # The seeds: every file or directory listed in seeds/NAME.txt (comments dropped).
  while read -r entry _; do
    case "$entry" in ''|'#'*) continue ;; esac
    if [ -d "$entry" ]; then cp -n "$entry"/* "$corpus"/ 2>/dev/null || true; else cp -n "$entry" "$corpus"/; fi
  done < "tests/fuzz/seeds/$h.txt"
  before=$(find "$corpus" -type f | wc -l)
  bin=build-fuzz/bin/fuzz_$h
  log=build-fuzz/fuzz_$h.log
  : > "$log"
  start=$(date +%s)
  executed=0 legs=0 slowest=0 code=0
  while [ "$executed" -lt "$runs" ]; do
    cap=()
    if [ "$seconds_cap" -gt 0 ]; then
      left=$((seconds_cap - ($(date +%s) - start)))
      [ "$left" -gt 0 ] || break
      cap=(-max_total_time="$left")
    fi
    legs=$((legs + 1))
    leg=build-fuzz/fuzz_$h.leg.log
    set +e
    "$bin" -runs=$((runs - executed)) "${cap[@]}" -timeout=1 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$artifacts/" "$corpus" >"$leg" 2>&1
    code=$?
    set -e
    cat "$leg" >> "$log"
    executed=$((executed + $(final_stat number_of_executed_units "$leg")))
    s=$(final_stat slowest_unit_time_sec "$leg")
    [ "$s" -le "$slowest" ] || slowest=$s
    [ "$code" -ne 0 ] || break
    mapfile -t timeouts < <(find "$artifacts" -maxdepth 1 -type f -name 'timeout-*')
    [ ${#timeouts[@]} -eq 1 ] && [ "$legs" -le "$max_resumes" ] || break
    best="" best_cpu=""
    for _ in 1 2 3; do
      ms=$("$bin" -runs=1 -timeout=10 "${timeouts[0]}" 2>&1 | grep -o 'in [0-9]* ms' | grep -o '[0-9]*' || echo 99999)
      [ -n "$best" ] && [ "$best" -le "$ms" ] || best=$ms
      cpu=$(( $(cpu_ms "${timeouts[0]}") - $(cpu_ms "$empty") ))
      [ -n "$best_cpu" ] && [ "$best_cpu" -le "$cpu" ] || best_cpu=$cpu
    done
    [ "$best" -lt "$limit_ms" ] || [ "$best_cpu" -lt "$limit_ms" ] || break
    mkdir -p "$artifacts/load"
    mv "${timeouts[0]}" "$artifacts/load/"
    echo "$h: timeout after $executed executions; its input runs again in $best ms of wall time and $best_cpu ms of CPU time at best of 3 (the machine's load, not a hang): kept in $artifacts/load/, going on" | tee -a "$report"
    code=0
  done
  seconds=$(( $(date +%s) - start ))
  found=$(find "$artifacts" -maxdepth 1 -type f | wc -l)
  reports=$(grep -c -E 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:' "$log" || true)
  line="$h: $executed of $runs executions in $seconds s ($(( executed / (seconds > 0 ? seconds : 1) ))/s, $legs leg(s), slowest"
  line+=" $slowest s, peak RSS $(final_stat peak_rss_mb "$log") MB), exit $code, corpus $before ->"
  line+=" $(find "$corpus" -type f | wc -l), artifacts $found, sanitizer reports $reports"
  echo "$line" | tee -a "$report"
  # What a harness says of its own at exit (the mesh harness: reads that crashed or hung assimp).
  grep -E '^[a-z]+ harness: ' "$log" | tee -a "$report" || true
  [ "$code" -eq 0 ] && [ "$found" -eq 0 ] || status=1
done
exit $status

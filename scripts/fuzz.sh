#!/usr/bin/env bash
# Runs the libFuzzer harnesses of tests/fuzz under AddressSanitizer +
# UndefinedBehaviorSanitizer, one after the other (docs/design/reliability.md, "Fuzzing").
#   bash scripts/fuzz.sh [RUNS] [HARNESS...]
# RUNS executions per harness (default 1000000); HARNESS among scene robot
# teleop log cases sweep set mesh (default: all). Installs clang and
# libFuzzer if missing (install-deps.sh --fuzz), builds into build-fuzz/
# with clang, seeds build-fuzz/corpus/NAME from tests/fuzz/seeds/NAME.txt,
# and runs each harness with a 1 s hang limit and a 2 GB memory limit.
# A crash, hang or sanitizer report stops that harness and leaves its input
# in build-fuzz/artifacts/NAME/; the summary of every harness (executions,
# their rate, the slowest, new corpus inputs, artifacts, and what the harness
# reports itself) is printed and kept in build-fuzz/report.txt.
# Exit status: 0 when no harness left an artifact.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
runs=${1:-1000000}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(scene robot teleop log cases sweep set mesh)

bash scripts/install-deps.sh --fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVINESIM_FUZZ=ON -DVINESIM_SANITIZE=ON \
  -DVINESIM_BUILD_BENCH=OFF >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build build-fuzz -j"${VINESIM_JOBS:-2}" --target "${targets[@]}"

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
  log=build-fuzz/fuzz_$h.log
  start=$(date +%s)
  set +e
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "build-fuzz/bin/fuzz_$h" -runs="$runs" -timeout=1 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$corpus" >"$log" 2>&1
  code=$?
  set -e
  seconds=$(( $(date +%s) - start ))
  stat() { grep -o "stat::$1: *[0-9]*" "$log" | grep -o '[0-9]*$' || echo "?"; }
  found=$(find "$artifacts" -type f | wc -l)
  reports=$(grep -c -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:' "$log" || true)
  line="$h: $(stat number_of_executed_units) executions in $seconds s ($(stat average_exec_per_sec)/s, slowest"
  line+=" $(stat slowest_unit_time_sec) s, peak RSS $(stat peak_rss_mb) MB), exit $code, corpus $before ->"
  line+=" $(find "$corpus" -type f | wc -l), artifacts $found, sanitizer/libFuzzer reports $reports"
  echo "$line" | tee -a "$report"
  # What a harness says of its own at exit (the mesh harness: reads that crashed or hung assimp).
  grep -E '^[a-z]+ harness: ' "$log" | tee -a "$report" || true
  [ "$code" -eq 0 ] && [ "$found" -eq 0 ] || status=1
done
exit $status

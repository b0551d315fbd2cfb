#!/usr/bin/env bash
# The test suite under sanitizers, in its own build directory:
#   bash scripts/sanitize.sh          AddressSanitizer + UndefinedBehaviorSanitizer, build-asan/,
#                                     every test but those labelled long
#   bash scripts/sanitize.sh thread   ThreadSanitizer, build-tsan/, the multi-threaded paths:
#                                     sweep and regress with --jobs 2 (docs/design/reliability.md, "Threads")
# Installs what is missing first (install-deps.sh). Prints the time each
# stage took; the exit status is that of the tests.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
mode=${1:-address}
jobs=${VINESIM_JOBS:-2}
bash scripts/install-deps.sh
stage() { printf 'sanitize: %s took %d s\n' "$1" "$(( $(date +%s) - $2 ))"; }

case "$mode" in
  address)
    t=$(date +%s)
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVINESIM_SANITIZE=ON -DVINESIM_BUILD_BENCH=OFF >/dev/null
    cmake --build build-asan -j"$jobs"
    stage "the ASan + UBSan build" "$t"
    t=$(date +%s)
    set +e
    # allocator_may_return_null: an allocation over a mesh reader's memory
    # bound fails as glibc's would (scenes/isolated_call.h), not as a report.
    # LSan leaves out the leaks inside Debian's libraries listed in scripts/lsan.supp.
    ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 LSAN_OPTIONS=suppressions=$root/scripts/lsan.supp \
      UBSAN_OPTIONS=print_stacktrace=1 \
      ctest --test-dir build-asan -LE long --output-on-failure -j"$jobs"
    code=$?
    set -e
    stage "the suite under ASan + UBSan (label long left out)" "$t"
    exit $code
    ;;
  thread)
    t=$(date +%s)
    cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVINESIM_TSAN=ON -DVINESIM_BUILD_TESTS=OFF \
      -DVINESIM_BUILD_BENCH=OFF >/dev/null
    cmake --build build-tsan -j"$jobs" --target vinesim
    stage "the TSan build" "$t"
    t=$(date +%s)
    work=build-tsan/work
    rm -rf "$work"; mkdir -p "$work"
    export TSAN_OPTIONS="halt_on_error=1 exitcode=66"
    status=0
    build-tsan/bin/vinesim sweep tests/batch/tiny_sweep.yaml --out "$work/sweep" --jobs 2 --quiet || status=$?
    echo "sanitize: sweep --jobs 2 exit $status"
    code=0
    build-tsan/bin/vinesim regress tests/regress/paper_gains.yaml --jobs 2 --junit "$work/paper_gains.junit.xml" \
      --quiet || code=$?
    echo "sanitize: regress --jobs 2 exit $code"
    [ "$code" -eq 0 ] || status=$code
    stage "sweep and regress under TSan" "$t"
    [ "$status" -ne 66 ] || echo "sanitize: ThreadSanitizer reported a data race (exit 66)"
    exit $status
    ;;
  *) echo "usage: sanitize.sh [address|thread]" >&2; exit 2 ;;
esac

#!/bin/sh
# usage: regress_update.sh VINESIM SOURCE_DIR WORKDIR
# --update on a case file with wrong goldens and comments: before, regress
# misses (exit 1); --update rewrites only the golden values (every other
# line, comments included, byte-identical) and stores a reference tip path;
# after, regress passes (exit 0), tip_path_deviation_m included (0 against
# its own run's path, as the runs are bit-identical). The exact state_hash
# golden: a wrong one misses by name, --update writes the run's hash inside
# the golden's quotes, and a tolerance on it is a file:line error.
set -u
vinesim=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
cat > "$work/cases.yaml" <<YAML
# header comment: kept by --update
kind: cases
cases:
  - name: tiny   # trailing comment: kept
    scene: $src/scenes/robosoft2018.yaml
    overrides: {duration_s: 0.5}
    metrics:
      - {name: slack_max_m, golden: 99, tolerance: 0.001}   # wrong on purpose
      - name: buckled
        golden: true     # wrong on purpose
        tolerance: 0
      - {name: steps, golden: 1, tolerance: 0}
      - {name: state_hash, golden: "0000000000000000"}   # wrong on purpose
YAML
cp "$work/cases.yaml" "$work/before.yaml"
"$vinesim" regress "$work/cases.yaml" > "$work/out1.txt"; code=$?
[ $code -eq 1 ] || fail "wrong goldens: exit $code, expected 1"
grep -q "state_hash .*0000000000000000 .*MISS" "$work/out1.txt" || { cat "$work/out1.txt"; fail "a wrong state_hash is not a named miss"; }
"$vinesim" regress "$work/cases.yaml" --update > "$work/out2.txt"; code=$?
[ $code -eq 0 ] || fail "--update: exit $code"
[ -s "$work/cases.golden/tiny.tip.csv" ] || fail "no reference tip path written"
changed=$(diff "$work/before.yaml" "$work/cases.yaml" | grep -c '^>')
[ "$changed" -eq 4 ] || fail "--update changed $changed lines, expected the 4 golden lines"
grep -Eq '\{name: state_hash, golden: "[0-9a-f]{16}"\}   # wrong on purpose' "$work/cases.yaml" ||
  fail "state_hash golden not rewritten as a quoted 16-digit hash"
grep -q "# header comment: kept by --update" "$work/cases.yaml" || fail "header comment lost"
grep -q "golden: false     # wrong on purpose" "$work/cases.yaml" || fail "boolean golden or its comment not kept"
grep -q "{name: steps, golden: 500, tolerance: 0}" "$work/cases.yaml" || fail "steps golden not 500 (0.5 s at 1 ms)"
"$vinesim" regress "$work/cases.yaml" > "$work/out3.txt"; code=$?
[ $code -eq 0 ] || { cat "$work/out3.txt"; fail "after --update: exit $code"; }
[ -s "$work/cases.junit.xml" ] || fail "no JUnit report next to the case file"
grep -q 'failures="0"' "$work/cases.junit.xml" || fail "JUnit report has failures"
sed 's/golden: "\([0-9a-f]*\)"}/golden: "\1", tolerance: 0.5}/' "$work/cases.yaml" > "$work/tol.yaml"
"$vinesim" regress "$work/tol.yaml" > "$work/out4.txt" 2>&1; code=$?
[ $code -eq 2 ] || fail "a tolerance on state_hash: exit $code, expected 2"
grep -Eq "tol\.yaml:13:[0-9]+: error: .*compared exactly" "$work/out4.txt" || { cat "$work/out4.txt"; fail "no file:line error for the state_hash tolerance"; }
echo "ok: --update rewrote 4 golden values, kept comments and order; regress passes after it"

#!/bin/sh
# conformance/programs/check_manifest_errors.sh — ctest conformance_programs_manifest: the runner
# refuses (exit 2, before running anything) every malformed program manifest, so a typo cannot
# silently drop a program from the gate; and it accepts a well-formed one with nothing selected.
# Usage: check_manifest_errors.sh CONF_RUNNER SOURCE_DIR(conformance/) WORKDIR
set -u
runner=$1 src=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail=0
check() {  # EXPECTED_RC MANIFEST_TEXT
  printf '%b' "$2" > "$dir/p.txt"
  "$runner" --ours /bin/true --ref /bin/true --out "$dir/out" --tolerances "$src/tolerances.txt" \
    --xfail "$src/expected_failures.txt" --programs "$dir/p.txt" --program-dir "$dir" \
    --only no_such_case > "$dir/log.txt" 2>&1
  rc=$?
  if [ "$rc" -ne "$1" ]; then
    echo "FAIL: exit $rc (want $1) for manifest: $2"; cat "$dir/log.txt"; fail=1
  fi
}
check 2 'x demo_x 0 16 t -\n'             # no frames
check 2 'x demo_x 2 16 t\n'               # a column missing (or one too many)
check 2 'X demo_x 2 16 t -\n'             # name not [a-z0-9_]
check 2 'x ../demo_x 2 16 t -\n'          # a path, not a file name
check 2 'x demo_a 1 16 t -\nx demo_b 1 16 t -\n'  # a name twice
# Well formed, but --only names a case nobody registers: the runner's usage error (2) comes
# after the manifest was accepted, so the message must be the --only one.
check 2 '# comment\n\nx demo_x 2 16 a,b 1:key:f\n'
grep -q "neither program registers" "$dir/log.txt" || { echo "FAIL: a well-formed manifest was refused"; cat "$dir/log.txt"; fail=1; }
[ $fail -eq 0 ] && echo "all malformed manifests refused"
exit $fail

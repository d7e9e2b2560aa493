#!/bin/bash
# test.sh -- the README test command: installs what is missing, builds every configuration, runs every test.
# Stages live in scripts/test.d/NN-name.sh and run in order; TMK_STAGES="10-native 20-sanitize"
# runs only those. Ends with one "N passed, N failed" line; exits non-zero when anything failed.
set -uo pipefail
. "$(dirname "$0")/lib.sh"
cd "$TMK_ROOT"
t_start=$(date +%s)

need_pkgs gcc g++ meson ninja-build pkg-config

TMK_STAGE_FAILED=""
for f in scripts/test.d/*.sh; do
  name=$(basename "$f" .sh)
  if [ -n "${TMK_STAGES:-}" ] && ! [[ " $TMK_STAGES " == *" $name "* ]]; then continue; fi
  stage "$f"
done
read -r TMK_PASSED TMK_FAILED < <(tally_sum)
rm -f "$TMK_TALLY_FILE"

echo
echo "=== stage times"
printf "%b" "$TMK_STAGE_TIMES"
printf '%-24s %4ds\n' "total" $(( $(date +%s) - t_start ))
[ -n "$TMK_STAGE_FAILED" ] && echo "failed stages:$TMK_STAGE_FAILED"
echo "tmk: $TMK_PASSED passed, $TMK_FAILED failed"
[ "$TMK_FAILED" -eq 0 ] && [ -z "$TMK_STAGE_FAILED" ]

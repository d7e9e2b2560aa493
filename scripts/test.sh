#!/bin/bash
# test.sh -- the README test command: installs what is missing, builds every configuration, runs every test.
# Stages live in scripts/test.d/NN-name.sh and run in order; TMK_STAGES="10-native 20-sanitize"
# runs only those, --quick only the native and sanitizer stages (the edit-test loop). Ends with one
# "N passed, N failed" line; exits non-zero when anything failed.
set -uo pipefail
# Named, so that stages added later stay out of the quick run.
quick_stages="10-native 20-sanitize"
for arg in "$@"; do
  case $arg in
    --quick) TMK_STAGES=$quick_stages ;;
    -h|--help) sed -n '2,5s/^# \{0,1\}//p' "$0"; exit 0 ;;
    *) echo "usage: bash scripts/test.sh [--quick]   (TMK_STAGES=\"NN-name ...\" picks stages)" >&2; exit 2 ;;
  esac
done
. "$(dirname "$0")/lib.sh"
cd "$TMK_ROOT"
t_start=$(date +%s)

need_pkgs gcc g++ meson ninja-build pkg-config
# The whole command: the later stages' packages install in the background meanwhile.
if [ -z "${TMK_STAGES:-}" ]; then
  . python/venv.sh  # (TMK_PYTHON_PKGS)
  prefetch_pkgs build/test-prefetch.log
fi

TMK_STAGE_FAILED=""
ran=""
for f in scripts/test.d/*.sh; do
  name=$(basename "$f" .sh)
  if [ -n "${TMK_STAGES:-}" ] && ! [[ " $TMK_STAGES " == *" $name "* ]]; then continue; fi
  stage "$f"
  ran="$ran $name"
done
# A stage named but not found (a typo, a stage renamed) would otherwise pass by running nothing.
for name in ${TMK_STAGES:-}; do
  [[ "$ran " == *" $name "* ]] || { echo "no stage scripts/test.d/$name.sh"; TMK_STAGE_FAILED="${TMK_STAGE_FAILED} $name"; tally 0 1; }
done
if [ -n "${TMK_PREFETCH_PID:-}" ]; then
  wait "$TMK_PREFETCH_PID" 2>/dev/null || true
  echo "background install: $(tail -1 "$TMK_PREFETCH_LOG")"
fi
read -r TMK_PASSED TMK_FAILED < <(tally_sum)
rm -f "$TMK_TALLY_FILE"

echo
echo "=== stage times"
printf "%b" "$TMK_STAGE_TIMES"
child_cpu
printf '%-24s %4ds  (cpu %4ds)\n' "total" $(( $(date +%s) - t_start )) "$TMK_CPU"
[ -n "$TMK_STAGE_FAILED" ] && echo "failed stages:$TMK_STAGE_FAILED"
echo "tmk: $TMK_PASSED passed, $TMK_FAILED failed"
[ "$TMK_FAILED" -eq 0 ] && [ -z "$TMK_STAGE_FAILED" ]

#!/bin/bash
# test.sh -- the README test command: installs what is missing, builds every configuration, runs every test.
# Stages live in scripts/test.d/NN-name.sh; TMK_STAGES="10-native 20-sanitize" runs only those,
# --quick only the native and sanitizer stages (the edit-test loop). The whole command runs two
# stages at a time, each on its share of the cores, its output shown whole when it ends;
# TMK_STAGE_SLOTS=1 (the default with TMK_STAGES or --quick) runs them in order, output as it
# comes. Ends with one "N passed, N failed" line; exits non-zero when anything failed.
set -uo pipefail
# Named, so that stages added later stay out of the quick run.
quick_stages="10-native 20-sanitize"
for arg in "$@"; do
  case $arg in
    --quick) TMK_STAGES=$quick_stages ;;
    -h|--help) sed -n '2,7s/^# \{0,1\}//p' "$0"; exit 0 ;;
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

TMK_STAGE_RESULTS=$(mktemp)
stage_failed=""
files=() names=()
for f in scripts/test.d/*.sh; do
  name=$(basename "$f" .sh)
  if [ -n "${TMK_STAGES:-}" ] && ! [[ " $TMK_STAGES " == *" $name "* ]]; then continue; fi
  files+=("$f") names+=("$name")
done
# A stage named but not found (a typo, a stage renamed) would otherwise pass by running nothing.
for name in ${TMK_STAGES:-}; do
  [[ " ${names[*]} " == *" $name "* ]] || { echo "no stage scripts/test.d/$name.sh"; stage_failed="$stage_failed $name"; tally 0 1; }
done

# A subset runs in order: it is the edit-test loop, where output as it comes helps and where two
# stages side by side end later than one after another (--quick: 20-sanitize on one core alone
# takes longer than both stages on two).
if [ -n "${TMK_STAGES:-}" ]; then : "${TMK_STAGE_SLOTS:=1}"; else : "${TMK_STAGE_SLOTS:=2}"; fi
if [ "$TMK_STAGE_SLOTS" -le 1 ]; then
  for f in "${files[@]}"; do stage "$f"; done
else
  # Side by side, each stage on its share of the cores: one stage on all of them leaves cores idle
  # (its link steps, its last long test, pip, the fuzzers' replay) and its parallel jobs slow each
  # other down. On a 2-core Zen 3 VM in the same hour: 879 s wall and 1679 s CPU, against 1106 s
  # and 2002 s one after another (2026-12-17). A stage starts when the stages of its "# after:"
  # line have ended (those of them that run) and a slot is free: the longest ones first, so that
  # none of them is left to run alone at the end (TMK_STAGE_FIRST; then file order), and while
  # the background install runs, the stages that do not wait for it.
  first=${TMK_STAGE_FIRST:-"40-aarch64 10-native 60-fuzz 20-sanitize 62-memcheck"}
  order=()
  for name in $first; do [[ " ${names[*]} " == *" $name "* ]] && order+=("$name"); done
  for name in "${names[@]}"; do [[ " ${order[*]} " == *" $name "* ]] || order+=("$name"); done
  mkdir -p build/stage-logs
  declare -A pid_of=() done_=()
  running=0
  # eligible NAME -- NAME may start now: the stages it follows have ended or do not run.
  eligible() {
    local dep
    for dep in $(stage_after "scripts/test.d/$1.sh"); do
      [[ " ${names[*]} " == *" $dep "* ]] && [ -z "${done_[$dep]:-}" ] && return 1
    done
    return 0
  }
  while :; do
    while [ "$running" -lt "$TMK_STAGE_SLOTS" ]; do
      ready=()
      for name in "${order[@]}"; do
        [ -n "${pid_of[$name]:-}" ] || [ -n "${done_[$name]:-}" ] && continue
        eligible "$name" && ready+=("$name")
      done
      [ "${#ready[@]}" -gt 0 ] || break
      # While the background install runs, a stage that does not wait for it; if none can start,
      # one that waits for it starts anyway.
      pick=${ready[0]}
      if prefetch_running; then
        for name in "${ready[@]}"; do stage_needs_pkgs "scripts/test.d/$name.sh" || { pick=$name; break; }; done
      fi
      # Its share of TMK_JOBS (lib.sh: the cores): more compilers and tests at once than cores made
      # every stage slower (CPU 2270 s against 2002 s one after another, 2026-12-17). All of them
      # when nothing else runs now or can start until it ends.
      jobs_=$(( TMK_JOBS / TMK_STAGE_SLOTS )); [ "$jobs_" -ge 1 ] || jobs_=1
      [ "$running" -eq 0 ] && [ "${#ready[@]}" -eq 1 ] && jobs_=$TMK_JOBS
      TMK_JOBS=$jobs_ MESON_TESTTHREADS=$jobs_ stage "scripts/test.d/$pick.sh" > "build/stage-logs/$pick.log" 2>&1 &
      pid_of[$pick]=$!
      running=$((running + 1))
    done
    [ "$running" -gt 0 ] || break
    wait -n -p ended
    for name in "${names[@]}"; do
      if [ "${pid_of[$name]:-}" = "$ended" ]; then
        cat "build/stage-logs/$name.log"
        done_[$name]=1
        unset "pid_of[$name]"
        running=$((running - 1))
      fi
    done
  done
fi
if [ -n "${TMK_PREFETCH_PID:-}" ]; then
  wait "$TMK_PREFETCH_PID" 2>/dev/null || true
  echo "background install: $(tail -1 "$TMK_PREFETCH_LOG")"
fi
read -r TMK_PASSED TMK_FAILED < <(tally_sum)
rm -f "$TMK_TALLY_FILE"

echo
echo "=== stage times (wall, and CPU, which other load on the machine disturbs much less)"
for name in "${names[@]}"; do
  read -r _ rc wall cpu < <(grep "^$name " "$TMK_STAGE_RESULTS" || echo "$name 1 0 0")
  printf '%-24s %4ds  (cpu %4ds)\n' "$name" "$wall" "$cpu"
  [ "$rc" -eq 0 ] || stage_failed="$stage_failed $name"
done
rm -f "$TMK_STAGE_RESULTS"
child_cpu
printf '%-24s %4ds  (cpu %4ds)\n' "total" $(( $(date +%s) - t_start )) "$TMK_CPU"
[ -n "$stage_failed" ] && echo "failed stages:$stage_failed"
echo "tmk: $TMK_PASSED passed, $TMK_FAILED failed"
[ "$TMK_FAILED" -eq 0 ] && [ -z "$stage_failed" ]

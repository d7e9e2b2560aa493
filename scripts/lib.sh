# lib.sh -- what the README commands share: installing missing Debian packages, timed stages, tallies.
# Sourced, not run. Works as root on a minimal Debian 12 (apt only).

TMK_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
TMK_STAGE_TIMES=""
# Stages run in subshells, so counts go to a file: one "passed failed" line per tally.
: "${TMK_TALLY_FILE:=$(mktemp)}"
export TMK_TALLY_FILE
tally() { echo "$1 $2" >> "$TMK_TALLY_FILE"; }
tally_sum() { awk '{p+=$1; f+=$2} END {printf "%d %d\n", p, f}' "$TMK_TALLY_FILE"; }

# need_pkgs PKG... -- apt-get install the packages that are not installed yet (apt-get update first).
need_pkgs() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "== installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  # Another install (a second command of this project, unattended upgrades) may hold the lock.
  local lock=(-o DPkg::Lock::Timeout=600)
  $sudo apt-get "${lock[@]}" update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get "${lock[@]}" install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# meson_test DIR [ARGS...] -- run meson test in DIR and add its counts to the tallies.
meson_test() {
  local dir=$1; shift
  local log rc=0
  log=$(mktemp)
  { meson test -C "$dir" --print-errorlogs "$@" && echo 0 > "$log.rc" || echo $? > "$log.rc"; } 2>&1 | tee "$log" \
    | { grep -vE '^ *[0-9]+/[0-9]+ .* OK ' || true; }
  rc=$(cat "$log.rc"); rm -f "$log.rc"
  local ok fail
  ok=$(sed -n 's/^Ok: *\([0-9]*\).*/\1/p' "$log" | tail -1)
  fail=$(sed -n 's/^Fail: *\([0-9]*\).*/\1/p' "$log" | tail -1)
  local to
  to=$(sed -n 's/^Timeout: *\([0-9]*\).*/\1/p' "$log" | tail -1)
  rm -f "$log"
  tally "${ok:-0}" $(( ${fail:-0} + ${to:-0} ))
  [ -n "$ok" ] || tally 0 1   # meson test that ran nothing, or never started
  [ "$rc" -eq 0 ] && [ -n "$ok" ]
}

# check NAME CMD... -- one pass/fail check outside meson test, counted in the tallies.
check() {
  local name=$1; shift
  if "$@"; then
    tally 1 0; echo "ok    $name"
  else
    tally 0 1; echo "FAIL  $name"; return 1
  fi
}

# stage FILE -- source one stage script under a timer; a failing stage is reported, not fatal.
stage() {
  local f=$1 name t0 t1
  name=$(basename "$f" .sh)
  echo
  echo "=== stage $name"
  t0=$(date +%s)
  # Not under "if": bash ignores set -e in a tested context, even inside a subshell.
  ( set -e; . "$f" )
  if [ $? -ne 0 ]; then
    echo "=== stage $name FAILED"
    TMK_STAGE_FAILED="${TMK_STAGE_FAILED:-} $name"
    tally 0 1   # the stage itself (a build error, a missing tool) counts as a failure
  fi
  t1=$(date +%s)
  TMK_STAGE_TIMES="$TMK_STAGE_TIMES$(printf '%-24s %4ds' "$name" $((t1 - t0)))\n"
}

# setup_build DIR [MESON ARGS...] -- configure DIR (reconfigure if it exists) and build it.
setup_build() {
  local dir=$1; shift
  if [ -f "$dir/build.ninja" ]; then
    meson setup --reconfigure "$dir" "$@" >/dev/null || { rm -rf "$dir"; meson setup "$dir" "$@" >/dev/null; }
  else
    rm -rf "$dir"; meson setup "$dir" "$@" >/dev/null
  fi
  ninja -C "$dir" | { grep -vE "^\[[0-9]+/[0-9]+\] " || true; }
}

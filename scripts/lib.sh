# lib.sh -- what the README commands share: installing missing Debian packages, timed stages, tallies.
# Sourced, not run. Works as root on a minimal Debian 12 (apt only).

TMK_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# Stages run in subshells, so counts go to a file: one "passed failed" line per tally.
: "${TMK_TALLY_FILE:=$(mktemp)}"
export TMK_TALLY_FILE
tally() { echo "$1 $2" >> "$TMK_TALLY_FILE"; }
tally_sum() { awk '{p+=$1; f+=$2} END {printf "%d %d\n", p, f}' "$TMK_TALLY_FILE"; }

# need_pkgs PKG... -- apt-get install the packages that are not installed yet (apt-get update first).
# While test.sh's background install (prefetch_pkgs) runs, it waits for that to end first.
need_pkgs() {
  local missing=() p
  if prefetch_running; then
    local w0
    w0=$(date +%s)
    while prefetch_running; do sleep 1; done
    echo "== waited $(( $(date +%s) - w0 )) s for the background install (${TMK_PREFETCH_LOG:-})"
  fi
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

# What the later stages of the whole test command install besides TMK_AARCH64_PKGS (below) and
# python/venv.sh's TMK_PYTHON_PKGS: the packages those stages name themselves (each stage still asks
# for its own with need_pkgs; a package missing here is then installed by its stage, only later). On
# a fresh machine these downloads and installs took about a minute of the run (2026-12-17), apt's
# time, not the CPU's: test.sh installs them in the background while 10-native and 20-sanitize run.
TMK_LATER_PKGS=(binutils-aarch64-linux-gnu llvm-19 clang libclang-rt-14-dev valgrind cmake make gcovr
  binutils libc6-dev python3)

# prefetch_running -- test.sh's background install (TMK_PREFETCH_PID) has not ended. (Ended, it is
# a zombie until test.sh waits for it, and kill -0 still reaches it.)
prefetch_running() {
  [ -n "${TMK_PREFETCH_PID:-}" ] && kill -0 "$TMK_PREFETCH_PID" 2>/dev/null &&
    ! grep -q '^[0-9]* (.*) Z' "/proc/$TMK_PREFETCH_PID/stat" 2>/dev/null
}

# prefetch_pkgs LOG -- start installing the later stages' packages in the background (output to LOG);
# sets TMK_PREFETCH_PID, which need_pkgs waits for. python/venv.sh must be sourced.
prefetch_pkgs() {
  TMK_PREFETCH_LOG=$1
  mkdir -p "$(dirname "$TMK_PREFETCH_LOG")"
  local pkgs=("${TMK_AARCH64_PKGS[@]}" "${TMK_PYTHON_PKGS[@]}" "${TMK_LATER_PKGS[@]}")
  ( t0=$(date +%s); need_pkgs "${pkgs[@]}" && echo "done in $(( $(date +%s) - t0 )) s" ) \
    > "$TMK_PREFETCH_LOG" 2>&1 &
  TMK_PREFETCH_PID=$!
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

# child_cpu -- TMK_CPU: CPU seconds (user + system) of every finished child of this shell, from
# bash's times (run in this shell: in a command substitution it would see only that subshell).
child_cpu() {
  times > "$TMK_TALLY_FILE.times"
  TMK_CPU=$(awk 'NR == 2 { s = 0
    for (i = 1; i <= NF; i++) { m = $i; sub(/m.*/, "", m); x = $i; sub(/^[0-9]+m/, "", x); sub(/s$/, "", x); s += m * 60 + x }
    printf "%d\n", s }' "$TMK_TALLY_FILE.times")
  rm -f "$TMK_TALLY_FILE.times"
}

# stage FILE -- source one stage script under a timer; a failing stage is reported, not fatal.
# Appends "NAME STATUS WALL CPU" to TMK_STAGE_RESULTS (test.sh runs stages side by side, each in
# its own subshell, so results go through a file as the tallies do).
stage() {
  local f=$1 name t0 t1 c0 c1 rc=0
  name=$(basename "$f" .sh)
  echo
  echo "=== stage $name"
  t0=$(date +%s)
  child_cpu; c0=$TMK_CPU
  # Not under "if": bash ignores set -e in a tested context, even inside a subshell.
  ( set -e; . "$f" )
  if [ $? -ne 0 ]; then
    rc=1
    echo "=== stage $name FAILED"
    tally 0 1   # the stage itself (a build error, a missing tool) counts as a failure
  fi
  t1=$(date +%s)
  child_cpu; c1=$TMK_CPU
  # Wall time, and CPU time, which other load on the machine disturbs much less.
  echo "$name $rc $((t1 - t0)) $((c1 - c0))" >> "$TMK_STAGE_RESULTS"
  return "$rc"
}

# stage_after FILE -- the stages FILE's stage must follow (its "# after:" line): they build or
# install what it uses (build/test-native, the install, build/test-aarch64).
stage_after() { sed -n 's/^# after: *\([0-9a-z -]*\).*/\1/p' "$1"; }

# stage_needs_pkgs FILE -- FILE installs packages of its own (need_pkgs): with the background
# install still running, it would wait for that.
stage_needs_pkgs() { grep -q '^[^#]*need_pkgs' "$1"; }

# ninja's parallel jobs: one a core (ninja's default is cores + 2, more compilers at once than cores
# on a machine that other builds share); TMK_JOBS overrides.
: "${TMK_JOBS:=$(nproc)}"

# setup_build DIR [MESON ARGS...] [-- TARGETS...] -- configure DIR (unless it is configured with
# these arguments already) and build it: everything, or only TARGETS.
setup_build() {
  local dir=$1 args=() targets=(); shift
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do args+=("$1"); shift; done
  [ $# -gt 0 ] && { shift; targets=("$@"); }
  # A tree configured with other arguments starts over: meson setup --reconfigure (1.0) keeps the
  # old c_args. With the same ones ninja reruns meson itself when a meson.build changed.
  local want
  want=$(printf '%s\n' "CC=${CC:-}" "${args[@]}")
  if ! [ -f "$dir/build.ninja" ] || [ "$(cat "$dir/tmk-setup-args" 2>/dev/null)" != "$want" ]; then
    rm -rf "$dir"
    local log
    log=$(mktemp)
    meson setup "$dir" "${args[@]}" > "$log" 2>&1 || { tail -25 "$log"; rm -f "$log"; return 1; }
    rm -f "$log"
    echo "$want" > "$dir/tmk-setup-args"
  fi
  ninja_build "$dir" "${targets[@]}"
}

# native_build -- bring 10-native's build (build/test-native: release, warnings as errors) up to
# date for the stages that run its programs again (30-qemu-x86, 62-memcheck), configuring it when
# 10-native did not run first.
TMK_NATIVE_ARGS=(--werror -Dbench=disabled)
native_build() {
  if [ -f build/test-native/build.ninja ]; then
    ninja_build build/test-native
  else
    setup_build build/test-native "${TMK_NATIVE_ARGS[@]}"
  fi
}

# The sanitizer builds' optimisation and debug info (20-sanitize, 40-aarch64's ASan build, 61-tsan):
# -O1 with line tables (-g1), not debugoptimized's -O2 -g: ASan and UBSan instrument every access
# and operation of the inlined kernel bodies, which made these compiles the largest share of the
# test command's CPU time, and -O1 -g1 halves them. What the sanitizers check is the same at -O1
# (it is the level ASan's documentation recommends), and every report's stack trace keeps its
# file:line (only variables and types are gone from the debug info). The tests run slower at -O1
# (20-sanitize's, summed: 99 s against 55 s at -O2) but the build takes half as long (about 38 s
# of wall, the stage's 88 s less its tests, against 80 s measured at -O2): the stage is about 20 s
# shorter (Zen 3, 2026-12-17).
# (b_ndebug=false: assertions stay on, as in debugoptimized; -g1 comes only from c_args.)
TMK_SAN_OPT=(-Doptimization=1 -Ddebug=false -Db_ndebug=false -Dc_args=-g1)

# 40-aarch64's plain cross build (build/test-aarch64) and what it needs; 35-mca reads its kernel objects.
TMK_AARCH64_PKGS=(gcc-aarch64-linux-gnu g++-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user)
TMK_AARCH64_ARGS=(--cross-file cross/aarch64-linux-gnu.ini --werror -Dbench=disabled)

# ninja_build DIR [TARGETS...] -- bring a configured DIR up to date (ninja reruns meson when a meson.build changed).
ninja_build() {
  local dir=$1; shift
  ninja -C "$dir" -j "$TMK_JOBS" "$@" | { grep -vE "^\[[0-9]+/[0-9]+\] |^ninja: (Entering|no work)" || true; }
}

# install_tmk -- README's "build and install the library" recipe (-Dtests=false -Dbench=disabled)
# into build/test-install/prefix, once per test command: the stages that consume an installed tmk
# (50-install, 63-embed) share it, and each still runs alone. Sets TMK_PREFIX, TMK_LIBDIR (the
# Debian multiarch lib/<triplet> meson picks), TMK_PC_DIR (where tmk.pc is) and TMK_INSTALL_BUILD.
install_tmk() {
  local dir=$TMK_ROOT/build/test-install
  TMK_PREFIX=$dir/prefix
  TMK_INSTALL_BUILD=$dir/build
  # The tally file is unique to one test command: the install is current when it names it.
  if [ "$(cat "$dir/installed-for" 2>/dev/null)" != "$TMK_TALLY_FILE" ]; then
    setup_build "$TMK_INSTALL_BUILD" --prefix="$TMK_PREFIX" --werror -Dtests=false -Dbench=disabled
    rm -rf "$TMK_PREFIX"
    meson install -C "$TMK_INSTALL_BUILD" --quiet >/dev/null
    echo "$TMK_TALLY_FILE" > "$dir/installed-for"
  fi
  local pc
  pc=$(find "$TMK_PREFIX" -name tmk.pc | head -n 1)
  [ -n "$pc" ] || { echo "no tmk.pc under $TMK_PREFIX"; return 1; }
  TMK_PC_DIR=$(dirname "$pc")
  TMK_LIBDIR=$(dirname "$TMK_PC_DIR")
}

# cpu_runs ISA -- this CPU and OS can run ISA, by /proc/cpuinfo (Linux lists a feature only when the
# OS saves its registers), independently of tmk's own detection.
cpu_runs() {
  local flags need f
  flags=" $(grep -m1 -E '^(flags|Features)' /proc/cpuinfo | cut -d: -f2) "
  case $1 in
    scalar) return 0 ;;
    sse2) need="sse2" ;;
    avx2) need="avx2 fma" ;;
    avx512) need="avx512f avx512dq avx512vl avx2 fma" ;;
    neon) need="asimd" ;;
    *) return 1 ;;
  esac
  for f in $need; do [[ "$flags" == *" $f "* ]] || return 1; done
}

# The CPU models qemu-x86_64 emulates and the ISA tmk's detection must pick on each, as MODEL=ISA:
# a CPU without FMA, AVX2, AVX, XSAVE (so no OS-saved YMM state) or cpuid leaf 7 must not get avx2.
TMK_QEMU_PICKS="Nehalem=sse2 Haswell=avx2 Haswell,-fma=sse2 Haswell,-avx2=sse2 Haswell,-avx=sse2 Haswell,-xsave=sse2 Haswell,level=6=sse2"

# picks WANT CMD... -- CMD (tests/isa_probe, maybe under qemu) prints WANT.
picks() {
  local want=$1 got; shift
  got=$("$@" 2>/dev/null) || { echo "      exit status $? from: $*"; return 1; }
  [ "$got" = "$want" ] || { echo "      got '$got', want '$want' from: $*"; return 1; }
}

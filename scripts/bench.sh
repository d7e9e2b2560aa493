#!/bin/bash
# bench.sh -- the README bench command: installs what is missing, builds the harness, runs the report.
#
# Prints the summary (strategies x ISAs x sizes against the reference and the machine's limits, f64
# beside f32, whole splines, the basis-aware kernels in interleaved rounds, the lookup-table
# tradeoff: op counts, accuracy, time, verdict; then every target of issues 3, 6 and 8 with PASS or
# MISS, computed) and writes, in the build directory:
#   tmk_bench.json (google-benchmark's JSON), tmk_report.json, summary.txt, tmk_tradeoff.png.
#
# Default run, a subset of the matrix that still answers every question (about 1.5 minutes on a
# quiet machine once built; more on a busy one):
#   every available ISA; n = 1024 (L1), 65536 (L2), 2^24 (memory); direct; batched with 1, 4 and 8
#   channels; tables of 16, 64, 256, 1000, 4096 and 65536 entries; the reference; the peers (naive
#   loop -march=native and baseline, glm::catmullRom); the other bases (Bezier, B-spline, Hermite,
#   Catmull-Rom's derivative) as served and forced general at n = 1024; the machine limits (FMA
#   peaks, streaming with ordinary and non-temporal stores); 0.1 s a row, 1 repetition.
#   On the best ISA only, the rows a target names: direct and batched 4 channels at n = 512 and
#   4096; f64 direct at n = 1024; spline_eval with sorted u, 10^6 parameters over 10^3 and 10^6
#   control values, one channel and three; spline_sample at 256 per segment over 4096 segments;
#   direct at n = 10^6 and 2^20 (what those are compared with). Then 31 interleaved rounds of
#   every comparison a target line makes (served vs forced general vs glm at n = 1024; n = 1, 4,
#   16; direct vs batched 4 channels at n = 512, 4096, 2^16 and 2^24; n = 2^24 against the
#   streaming limits; the splines beside their direct rows).
# Options (anything else goes to tmk_bench, e.g. --benchmark_filter=REGEX --benchmark_repetitions=N):
#   --full          everything on every ISA: n = 256, 512, 1024, 4096, 65536, 2^22, 2^24; batched
#                   1, 2, 3, 4, 8; f64 direct, batched 1 and 4, tables 1000 and 65536 at n = 1024
#                   and 2^22; every spline row (random u too, a Bezier step-3 chain, 16 per
#                   segment, f64); n = 1, 4, 16 rows; the interleaved rounds on every ISA
#   --long          steadier numbers: 0.2 s a row, 3 repetitions, 61 rounds (about 5 times longer)
#   --python        also build the Python module (a fresh build/python-venv, as the README's route)
#                   and run bench/python_bench.py; without it, that bench runs when
#                   build/python-venv already holds the module (scripts/test.d/45-python.sh makes
#                   it; the Python bench takes about 2 minutes more); --no-python skips it
#   --isa=LIST      e.g. --isa=avx2,avx512         (or TMK_BENCH_ISA=avx2,avx512)
#   --sizes=LIST    e.g. --sizes=512,1024,2^22     (or TMK_BENCH_SIZES=...)
#   --channels=LIST, --entries=LIST, --f64_sizes=LIST, --rounds=R, --round_ms=X, --max_gib=X
#                   see tmk_bench --help
# TMK_BENCH_BUILD picks the build directory (default build/bench). Peak memory stays under 4 GiB
# (the largest default row, 8 channels at n = 2^24, holds 41 arrays of 64 MiB).
set -euo pipefail
. "$(dirname "$0")/lib.sh"
cd "$TMK_ROOT"
t_start=$(date +%s)

need_pkgs gcc g++ meson ninja-build pkg-config libbenchmark-dev libglm-dev python3-matplotlib

build=${TMK_BENCH_BUILD:-build/bench}
setup_build "$build" -Dbench=enabled -Dtests=false

args=(--benchmark_min_time=0.1)
long= python=auto
for a in "$@"; do
  [ "$a" = "--long" ] && args=(--benchmark_min_time=0.2 --benchmark_repetitions=3 --rounds=61) && long=--long
  [ "$a" = "--python" ] && python=yes
  [ "$a" = "--no-python" ] && python=no
done
venv=$TMK_ROOT/build/python-venv
if [ "$python" = yes ]; then
  . python/venv.sh
  need_pkgs "${TMK_PYTHON_PKGS[@]}"
  tmk_python_venv "$venv" "$build/python-pip.log"
fi
[ -n "${TMK_BENCH_ISA:-}" ] && args+=("--isa=$TMK_BENCH_ISA")
[ -n "${TMK_BENCH_SIZES:-}" ] && args+=("--sizes=$TMK_BENCH_SIZES")
for a in "$@"; do
  case "$a" in --long|--python|--no-python) ;; *) args+=("$a") ;; esac   # after the defaults, so the caller's flags win
done

t_built=$(date +%s)
report=$build/tmk_report.json json=$build/tmk_bench.json png=$build/tmk_tradeoff.png
rm -f "$report" "$json" "$png"
"$build/bench/tmk_bench" --report --report_out="$report" --benchmark_out="$json" \
  --benchmark_out_format=json "${args[@]}" | tee "$build/summary.txt"
# --help or --benchmark_list_tests run nothing, and leave nothing to plot.
if [ -s "$report" ] && [ -s "$json" ]; then
  /usr/bin/python3 bench/plot.py --bench "$json" --report "$report" -o "$png"
  echo "summary: $build/summary.txt  JSON: $json $report  plot: $png"
fi
# The Python module's bench (issue 15), when the module is there and the C bench ran (not for
# --help and the like): against the C call of this build.
if [ "$python" != no ] && [ -s "$report" ] && [ -x "$venv/bin/python" ] && (cd / && "$venv/bin/python" -c 'import tmk' 2>/dev/null); then
  echo
  "$venv/bin/python" bench/python_bench.py --libtmk "$build/libtmk.so" $long | tee "$build/python_summary.txt"
  echo "python summary: $build/python_summary.txt"
elif [ "$python" = auto ] && [ -s "$report" ]; then
  echo "(Python bench not run: no module in build/python-venv; --python builds it)"
fi
t_end=$(date +%s)
echo "time: $((t_end - t_start)) s in all, $((t_end - t_built)) s running"

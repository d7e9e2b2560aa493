# 60-fuzz -- the libFuzzer target (clang, ASan+UBSan) over every evaluation entry point.
# By default a reproducible run: fixed seeds and a fixed number of inputs (TMK_FUZZ_RUNS, default 2500)
# from the seeds in fuzz/corpus, so a test run gives the same verdict on every machine of a kind and a
# red stage is a finding, not luck. The inputs are split between two fuzzer processes, one a core
# (libFuzzer runs one input at a time): seeds TMK_FUZZ_SEED (default 1) and TMK_FUZZ_SEED + 1, each
# with TMK_FUZZ_RUNS / 2 inputs on top of its replay of the seeds, so together they mutate at least
# as many inputs as one process did; each has its own corpus directory, so neither reads what the
# other finds and both stay reproducible. TMK_FUZZ_SECONDS=N instead explores for N seconds from a
# random seed, one process (how to fuzz longer: fuzz/README.md). libFuzzer replays a whole corpus
# before it starts mutating, so each run starts from the seeds; new inputs go to
# build/fuzz/corpus-N, crashes to build/fuzz/crash-*.
need_pkgs clang libclang-rt-14-dev
fuzz_dir=build/fuzz
# The library with coverage for the fuzzer (fuzzer-no-link) and UB that aborts instead of printing.
CC=clang setup_build "$fuzz_dir" -Dtests=false -Dbench=disabled -Dbuildtype=debugoptimized \
  -Db_sanitize=address,undefined -Db_lundef=false \
  "-Dc_args=-fsanitize=fuzzer-no-link -fno-sanitize-recover=all"
clang -std=c11 -O2 -g -Wall -Wextra -Werror -ffp-contract=off \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -Iinclude -Ikernels -Isrc -Itests fuzz/*.c "$fuzz_dir/libtmk.a" -lm -o "$fuzz_dir/fuzz_eval"
rm -rf "$fuzz_dir"/corpus*
nseeds=$(ls fuzz/corpus | wc -l)
fuzz_rc=0
# fuzz_job N ARGS... -- one fuzzer process, its new inputs in corpus-N, its log fuzz-N.log; exit status in fuzz-N.rc.
fuzz_job() {
  local n=$1 rc=0; shift
  mkdir -p "$fuzz_dir/corpus-$n"
  ASAN_OPTIONS=detect_leaks=1 "$fuzz_dir/fuzz_eval" "$@" \
    -timeout=60 -print_final_stats=1 -artifact_prefix="$fuzz_dir/" \
    "$fuzz_dir/corpus-$n" fuzz/corpus > "$fuzz_dir/fuzz-$n.log" 2>&1 || rc=$?
  echo "$rc" > "$fuzz_dir/fuzz-$n.rc"
}
if [ -n "${TMK_FUZZ_SECONDS:-}" ]; then
  # Exploration: time-boxed, random seed, faster inputs favoured (scheduling then depends on timing).
  fuzz_mode="${TMK_FUZZ_SECONDS}s"
  fuzz_jobs=(1)
  fuzz_job 1 -max_total_time="$TMK_FUZZ_SECONDS" -entropic_scale_per_exec_time=1
else
  # Reproducible: nothing here depends on the clock, except a generous cap against a hung machine.
  # -runs counts the replayed seeds (and the empty input) too: each process gets them on top.
  seed=${TMK_FUZZ_SEED:-1}
  runs=${TMK_FUZZ_RUNS:-2500}
  per=$(( (runs + 1) / 2 + nseeds + 1 ))
  fuzz_mode="seeds $seed and $((seed + 1)), $(( (runs + 1) / 2 )) inputs each after the $nseeds seeds"
  fuzz_jobs=(1 2)
  # Side by side when TMK_JOBS allows (test.sh gives a stage one job while another stage runs).
  fuzz_job 1 -seed="$seed" -runs="$per" -max_total_time=600 &
  [ "$TMK_JOBS" -ge 2 ] || wait
  fuzz_job 2 -seed="$((seed + 1))" -runs="$per" -max_total_time=600 &
  wait
fi
for n in "${fuzz_jobs[@]}"; do
  fuzz_log="$fuzz_dir/fuzz-$n.log"
  rc=$(cat "$fuzz_dir/fuzz-$n.rc")
  fuzz_execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$fuzz_log")
  fuzz_rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$fuzz_log")
  echo "fuzz_eval $n: ${fuzz_execs:-?} executions (${fuzz_rate:-?}/s), corpus $(ls "$fuzz_dir/corpus-$n" | wc -l) inputs + $nseeds seeds"
  if [ "$rc" -ne 0 ]; then
    fuzz_rc=$rc
    grep -E -A12 'tmk fuzz FAILURE|ERROR: (Address|Undefined|libFuzzer)|runtime error' "$fuzz_log" | head -40
    grep -E "Test unit written to" "$fuzz_log" || true
  fi
done
check "fuzz_eval ($fuzz_mode)" [ "$fuzz_rc" -eq 0 ]

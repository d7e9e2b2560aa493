# 60-fuzz -- the libFuzzer target (clang, ASan+UBSan) over every evaluation entry point.
# By default a reproducible run: a fixed seed (TMK_FUZZ_SEED, default 1) and a fixed number of inputs
# (TMK_FUZZ_RUNS, default 2500) from the seeds in fuzz/corpus, so a test run gives the same verdict on
# every machine of a kind and a red stage is a finding, not luck. TMK_FUZZ_SECONDS=N instead explores
# for N seconds from a random seed (how to fuzz longer: fuzz/README.md). libFuzzer replays a whole
# corpus before it starts mutating, so each run starts from the seeds; new inputs go to
# build/fuzz/corpus, crashes to build/fuzz/crash-*.
need_pkgs clang libclang-rt-14-dev
fuzz_dir=build/fuzz
# The library with coverage for the fuzzer (fuzzer-no-link) and UB that aborts instead of printing.
CC=clang setup_build "$fuzz_dir" -Dtests=false -Dbench=disabled -Dbuildtype=debugoptimized \
  -Db_sanitize=address,undefined -Db_lundef=false \
  "-Dc_args=-fsanitize=fuzzer-no-link -fno-sanitize-recover=all"
clang -std=c11 -O2 -g -Wall -Wextra -Werror -ffp-contract=off \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -Iinclude -Ikernels -Isrc -Itests fuzz/*.c "$fuzz_dir/libtmk.a" -lm -o "$fuzz_dir/fuzz_eval"
rm -rf "$fuzz_dir/corpus"
mkdir -p "$fuzz_dir/corpus"
fuzz_log="$fuzz_dir/fuzz.log"
fuzz_rc=0
if [ -n "${TMK_FUZZ_SECONDS:-}" ]; then
  # Exploration: time-boxed, random seed, faster inputs favoured (scheduling then depends on timing).
  fuzz_mode="${TMK_FUZZ_SECONDS}s"
  fuzz_args=(-max_total_time="$TMK_FUZZ_SECONDS" -entropic_scale_per_exec_time=1)
else
  # Reproducible: nothing here depends on the clock, except a generous cap against a hung machine.
  fuzz_mode="seed ${TMK_FUZZ_SEED:-1}, ${TMK_FUZZ_RUNS:-2500} inputs"
  fuzz_args=(-seed="${TMK_FUZZ_SEED:-1}" -runs="${TMK_FUZZ_RUNS:-2500}" -max_total_time=600)
fi
ASAN_OPTIONS=detect_leaks=1 "$fuzz_dir/fuzz_eval" "${fuzz_args[@]}" \
  -timeout=60 -print_final_stats=1 -artifact_prefix="$fuzz_dir/" \
  "$fuzz_dir/corpus" fuzz/corpus > "$fuzz_log" 2>&1 || fuzz_rc=$?
fuzz_execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$fuzz_log")
fuzz_rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$fuzz_log")
echo "fuzz_eval: ${fuzz_execs:-?} executions (${fuzz_rate:-?}/s), corpus $(ls "$fuzz_dir/corpus" | wc -l) inputs + $(ls fuzz/corpus | wc -l) seeds"
if [ "$fuzz_rc" -ne 0 ]; then
  grep -E -A12 'tmk fuzz FAILURE|ERROR: (Address|Undefined|libFuzzer)|runtime error' "$fuzz_log" | head -40
  grep -E "Test unit written to" "$fuzz_log" || true
fi
check "fuzz_eval ($fuzz_mode)" [ "$fuzz_rc" -eq 0 ]

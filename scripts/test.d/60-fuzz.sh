# 60-fuzz -- the libFuzzer target (clang, ASan+UBSan) over every evaluation entry point, for a bounded time.
# TMK_FUZZ_SECONDS (default 50) sets the time. Each run starts from the seeds in fuzz/corpus (libFuzzer
# replays a whole corpus before its clock starts, so a grown one would eat the budget); new inputs go
# to build/fuzz/corpus, crashes to build/fuzz/crash-*. fuzz/README.md says how to fuzz longer.
need_pkgs clang libclang-rt-14-dev
fuzz_dir=build/fuzz
# The library with coverage for the fuzzer (fuzzer-no-link) and UB that aborts instead of printing.
CC=clang setup_build "$fuzz_dir" -Dtests=false -Dbench=disabled -Dbuildtype=debugoptimized \
  -Db_sanitize=address,undefined -Db_lundef=false \
  "-Dc_args=-fsanitize=fuzzer-no-link -fno-sanitize-recover=all"
clang -std=c11 -O2 -g -Wall -Wextra -Werror -ffp-contract=off \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -Iinclude fuzz/fuzz_eval.c "$fuzz_dir/libtmk.a" -lm -o "$fuzz_dir/fuzz_eval"
rm -rf "$fuzz_dir/corpus"
mkdir -p "$fuzz_dir/corpus"
fuzz_log="$fuzz_dir/fuzz.log"
fuzz_rc=0
ASAN_OPTIONS=detect_leaks=1 "$fuzz_dir/fuzz_eval" -max_total_time="${TMK_FUZZ_SECONDS:-50}" \
  -timeout=60 -entropic_scale_per_exec_time=1 -print_final_stats=1 -artifact_prefix="$fuzz_dir/" \
  "$fuzz_dir/corpus" fuzz/corpus > "$fuzz_log" 2>&1 || fuzz_rc=$?
fuzz_execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$fuzz_log")
fuzz_rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$fuzz_log")
echo "fuzz_eval: ${fuzz_execs:-?} executions (${fuzz_rate:-?}/s), corpus $(ls "$fuzz_dir/corpus" | wc -l) inputs + $(ls fuzz/corpus | wc -l) seeds"
if [ "$fuzz_rc" -ne 0 ]; then
  grep -E -A12 'tmk fuzz FAILURE|ERROR: (Address|Undefined|libFuzzer)|runtime error' "$fuzz_log" | head -40
  grep -E "Test unit written to" "$fuzz_log" || true
fi
check "fuzz_eval ${TMK_FUZZ_SECONDS:-50}s" [ "$fuzz_rc" -eq 0 ]

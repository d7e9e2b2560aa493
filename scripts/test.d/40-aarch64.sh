# 40-aarch64 -- the whole suite cross-built for AArch64 (scalar and neon) and run under qemu-aarch64, then its NEON programs under ASan+UBSan.
# meson runs every test through the cross file's exe_wrapper (qemu-aarch64 -cpu cortex-a72 -L /usr/aarch64-linux-gnu).
# The sanitizer run happens even when the plain one failed: its findings often explain the failure.
need_pkgs "${TMK_AARCH64_PKGS[@]}"
rc=0
setup_build build/test-aarch64 "${TMK_AARCH64_ARGS[@]}"
# NEON at full count; the scalar ISA's programs (the same C that 10-native runs at full count on
# x86, here for AArch64's code generation and 113-bit long double) at TMK_AARCH64_SCALAR_SCALE of
# their random cases: emulated, they were a third of this stage's time. One meson test for both,
# so that the two cores stay busy to the end (two runs one after the other each ended on one long
# program, the other core idle); the wrapper gives the programs run with --isa scalar their scale.
a64_wrap=$PWD/build/aarch64-scalar-scale.sh
cat > "$a64_wrap" <<'WRAP'
#!/bin/sh
# meson test --wrapper of 40-aarch64: TMK_TEST_SCALE=$TMK_AARCH64_SCALAR_SCALE for "--isa scalar".
case " $* " in *" --isa scalar "*) TMK_TEST_SCALE=$TMK_AARCH64_SCALAR_SCALE; export TMK_TEST_SCALE ;; esac
exec "$@"
WRAP
chmod +x "$a64_wrap"
TMK_AARCH64_SCALAR_SCALE="${TMK_AARCH64_SCALAR_SCALE:-0.25}" \
  meson_test build/test-aarch64 --timeout-multiplier 4 --wrapper "$a64_wrap" --logbase testlog || rc=1
a64_asan=build/test-aarch64-asan
setup_build "$a64_asan" --cross-file cross/aarch64-linux-gnu.ini --werror -Dbench=disabled \
  "${TMK_SAN_OPT[@]}" -Db_sanitize=address,undefined -Db_lundef=false -- build.ninja
# LeakSanitizer needs ptrace, which qemu-user does not emulate: leaks are checked by 20-sanitize natively.
# The programs that drive the NEON kernels (the -neon ones), at a quarter of their random cases
# (TMK_AARCH64_ASAN_SCALE): what ASan and UBSan can find only here is in the NEON code, and they
# need its paths, not the case count (the run above checks NEON's values at full count). The rest
# is the same C on every ISA (the scalar kernels, errors, bad-inputs-table, embed, reach...), which
# 20-sanitize instruments natively at full count and the run above runs on AArch64; under ASan and
# qemu it was 300 of this stage's 1080 s of CPU (2026-12-17, Zen 3). TMK_AARCH64_ASAN_ALL=1 runs
# every test here.
# Only the programs those tests run are built (with every test, fused_model.c alone took 12 of the
# build's 68 s of CPU).
a64_asan_tests=$(meson test -C "$a64_asan" --list 2>/dev/null | sed -n 's/^tmk\(:[a-z0-9_-]*\)\? \/ //p')
a64_asan_exes=()  # (none named: everything)
if [ "${TMK_AARCH64_ASAN_ALL:-0}" != 1 ]; then
  a64_asan_tests=$(printf '%s\n' $a64_asan_tests | grep -E -- '-neon$')
  mapfile -t a64_asan_exes < <(meson introspect --tests "$a64_asan" | /usr/bin/python3 -c '
import json, os, sys
names, root = set(sys.argv[1].split()), os.path.realpath(sys.argv[2])
for t in json.load(sys.stdin):
    if t["name"] in names: print(os.path.relpath(os.path.realpath(t["cmd"][0]), root))' "$a64_asan_tests" "$a64_asan" | sort -u)
  [ "${#a64_asan_exes[@]}" -gt 0 ] || { echo "40-aarch64: no test programs for the ASan run"; exit 1; }
fi
ninja_build "$a64_asan" "${a64_asan_exes[@]}"
TMK_TEST_SCALE="${TMK_AARCH64_ASAN_SCALE:-0.25}" UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=0 \
  meson_test "$a64_asan" --no-rebuild --timeout-multiplier 4 $a64_asan_tests || rc=1
[ "$rc" -eq 0 ]

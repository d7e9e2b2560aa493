# 40-aarch64 -- the whole suite cross-built for AArch64 (scalar and neon) and run under qemu-aarch64, then under ASan+UBSan.
# meson runs every test through the cross file's exe_wrapper (qemu-aarch64 -L /usr/aarch64-linux-gnu).
# The sanitizer run happens even when the plain one failed: its findings often explain the failure.
need_pkgs "${TMK_AARCH64_PKGS[@]}"
rc=0
setup_build build/test-aarch64 "${TMK_AARCH64_ARGS[@]}"
# NEON at full count; the scalar ISA's programs (the same C that 10-native runs at full count on
# x86, here for AArch64's code generation and 113-bit long double) at TMK_AARCH64_SCALAR_SCALE of
# their random cases: emulated, they were a third of this stage's time.
mapfile -t scalar_tests < <(meson test -C build/test-aarch64 --list 2>/dev/null | sed -n 's/^.* \/ \(.*-scalar\)$/\1/p')
mapfile -t other_tests < <(meson test -C build/test-aarch64 --list 2>/dev/null | sed -n 's/^.* \/ //p' | grep -v -- '-scalar$')
[ "${#scalar_tests[@]}" -gt 0 ] && [ "${#other_tests[@]}" -gt 0 ] || { echo "40-aarch64: no tests listed" >&2; rc=1; }
meson_test build/test-aarch64 --timeout-multiplier 4 "${other_tests[@]}" || rc=1
TMK_TEST_SCALE="${TMK_AARCH64_SCALAR_SCALE:-0.25}" meson_test build/test-aarch64 --timeout-multiplier 4 "${scalar_tests[@]}" || rc=1
setup_build build/test-aarch64-asan --cross-file cross/aarch64-linux-gnu.ini --werror -Dbench=disabled \
  "${TMK_SAN_OPT[@]}" -Db_sanitize=address,undefined -Db_lundef=false
# LeakSanitizer needs ptrace, which qemu-user does not emulate: leaks are checked by 20-sanitize natively.
# Every test, at a quarter of its random cases (TMK_AARCH64_ASAN_SCALE): the run above checks NEON's
# values at full count, and what the sanitizers look for needs the code paths, not the case count
# (emulated and instrumented, the full count was half this stage's time).
TMK_TEST_SCALE="${TMK_AARCH64_ASAN_SCALE:-0.25}" UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=0 \
  meson_test build/test-aarch64-asan --timeout-multiplier 4 || rc=1
[ "$rc" -eq 0 ]

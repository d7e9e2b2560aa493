# 62-memcheck -- the main suite (tests/meson.build) under valgrind memcheck, AVX2 and below, at a reduced case count.
# valgrind 3.19 cannot decode AVX-512; it also hides AVX-512 from cpuid, so tmk never picks it
# there and the *-avx512 tests are simply not run. valgrind computes x87 long double in 64 bits, so the
# suite's long double references are not exact under it: this stage fails on what memcheck finds
# (invalid accesses, uninitialised values, leaks) and on crashes, not on a test's own verdict,
# which the native and sanitizer stages give. TMK_MEMCHECK_SCALE (default 0.05) sets the case count.
need_pkgs valgrind
mc_dir=build/test-memcheck
setup_build "$mc_dir" -Dbench=disabled -Dbuildtype=debugoptimized
mc_wrap="$PWD/$mc_dir/valgrind-wrap.sh"
cat > "$mc_wrap" <<'WRAP'
#!/bin/sh
valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect "$@"
rc=$?
[ "$rc" -eq 77 ] && exit 77
[ "$rc" -eq 99 ] || [ "$rc" -gt 128 ] && exit 1
[ "$rc" -ne 0 ] && echo "memcheck: clean, but the test itself exited $rc under valgrind" >&2
exit 0
WRAP
chmod +x "$mc_wrap"  # (add --track-origins=yes above to trace an uninitialised value)
mc_tests=$(meson test -C "$mc_dir" --list 2>/dev/null | sed -n 's/^tmk\(:[a-z0-9_-]*\)\? \/ //p' \
  | grep -vE '(-avx512|^embed-.*)$')
TMK_TEST_SCALE="${TMK_MEMCHECK_SCALE:-0.05}" meson_test "$mc_dir" --no-rebuild --wrapper "$mc_wrap" \
  --timeout-multiplier 4 $mc_tests
grep -h "memcheck: clean, but" "$mc_dir/meson-logs/testlog-valgrind-wrap.sh.txt" 2>/dev/null | sort | uniq -c || true

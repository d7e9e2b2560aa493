# 62-memcheck -- the main suite (tests/meson.build, 10-native's release build) under valgrind memcheck, AVX2 and below, at a reduced case count.
# after: 10-native (its programs, or its libtmk.so: lib.sh native_build)
# valgrind 3.19 cannot decode AVX-512; it also hides AVX-512 from cpuid, so tmk never picks it
# there and the *-avx512 tests are simply not run. valgrind computes x87 long double in 64 bits:
# tests/curves.c then stops comparing f64 values with its long double references (too few bits
# for the f64 bound) and keeps every other check. A test fails here on what memcheck finds
# (invalid accesses, uninitialised values, definite leaks), on a crash, and on its own verdict.
# TMK_MEMCHECK_SCALE (default 0.05) sets the case count.
# The programs are 10-native's (lib.sh native_build): memcheck needs no build of its own.
need_pkgs valgrind
mc_dir=build/test-native
native_build
mc_wrap="$PWD/build/valgrind-wrap.sh"
cat > "$mc_wrap" <<'WRAP'
#!/bin/sh
valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect "$@"
rc=$?
[ "$rc" -eq 99 ] && echo "memcheck: valgrind reported errors (above)" >&2
exit "$rc"
WRAP
chmod +x "$mc_wrap"  # (add --track-origins=yes above to trace an uninitialised value)
# curves, curve_obj and arclen have one test per fusedness group (tests/meson.build), which runs
# the group's ISAs (scalar and sse2, avx2 alone here) with the same calls on each. arclen-scalar and
# arclen-avx2 take 6 s and 4.5 s here (Zen 3, 2026-12-17): their
# reference (tests/arclen_ref.h) scales the speed so that valgrind's double-range long double
# cannot overflow it (at 2^900 it did, and its quadrature halved a NaN to 2^48 pieces: arclen was
# left out until then), and f64 values go unjudged here as in curves.
mc_tests=$(meson test -C "$mc_dir" --list 2>/dev/null | sed -n 's/^tmk\(:[a-z0-9_-]*\)\? \/ //p' \
  | grep -vE '(-avx512|^embed-.*)$')
TMK_TEST_SCALE="${TMK_MEMCHECK_SCALE:-0.05}" meson_test "$mc_dir" --no-rebuild --wrapper "$mc_wrap" \
  --logbase memcheck --timeout-multiplier 4 $mc_tests

# 25-dispatch-native -- -Ddispatch=native: built for AVX2+FMA by the compiler flags, no detection; the
# suite must find exactly scalar and avx2 built and available, TMK_ISA choosing between them.
# after: 10-native (its programs, or its libtmk.so: lib.sh native_build)
if [ "$(uname -m)" = x86_64 ] && grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo; then
  setup_build build/test-dispatch-native --werror -Dbench=disabled -Ddispatch=native \
    "-Dc_args=-mavx2 -mfma"
  grep -q "TMK_HAVE_AVX512" build/test-dispatch-native/build.ninja && { echo "avx512 kernels built in native mode"; exit 1; }
  native_build  # the runtime build to compare with (10-native's), when this stage runs alone
  check "native build runs no cpuid (the runtime build does)" \
    bash -c '! objdump -d build/test-dispatch-native/libtmk.a | grep -qw cpuid &&
             objdump -d build/test-native/libtmk.a | grep -qw cpuid'
  meson_test build/test-dispatch-native
else
  echo "skipped: this host cannot run an AVX2 build"
fi

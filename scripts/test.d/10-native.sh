# 10-native -- the release build with warnings as errors; the whole suite, once per available ISA.
# 30-qemu-x86 and 62-memcheck run this build's programs again (lib.sh native_build).
setup_build build/test-native "${TMK_NATIVE_ARGS[@]}"
meson_test build/test-native

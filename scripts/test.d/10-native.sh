# 10-native -- the release build with warnings as errors; the whole suite, once per available ISA.
setup_build build/test-native --werror -Dbench=disabled
meson_test build/test-native

# 20-sanitize -- the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer.
setup_build build/test-asan --werror -Dbench=disabled "${TMK_SAN_OPT[@]}" \
  -Db_sanitize=address,undefined -Db_lundef=false
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 meson_test build/test-asan

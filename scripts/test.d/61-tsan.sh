# 61-tsan -- ThreadSanitizer: threads racing tmk's first use, and evaluating while tmk_isa_select flips (tests/embed/threads.c).
# Only what this stage runs is built; the main suite runs under ASan and natively elsewhere.
tsan_dir=build/test-tsan
setup_build "$tsan_dir" -Dbench=disabled "${TMK_SAN_OPT[@]}" -Db_sanitize=thread -Db_lundef=false \
  -- tests/embed/embed_threads
# Any report fails the test: the children exit non-zero, and the parent counts them.
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" meson_test "$tsan_dir" --no-rebuild embed-threads

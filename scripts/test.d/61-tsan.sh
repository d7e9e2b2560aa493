# 61-tsan -- ThreadSanitizer: threads racing tmk's first use, and evaluating while tmk_isa_select flips (tests/embed/threads.c).
tsan_dir=build/test-tsan
tsan_args=(-Dbench=disabled -Dbuildtype=debugoptimized -Db_sanitize=thread -Db_lundef=false)
if [ -f "$tsan_dir/build.ninja" ]; then
  meson setup --reconfigure "$tsan_dir" "${tsan_args[@]}" >/dev/null
else
  rm -rf "$tsan_dir"; meson setup "$tsan_dir" "${tsan_args[@]}" >/dev/null
fi
# Only what this stage runs; the main suite runs under ASan and natively elsewhere.
ninja -C "$tsan_dir" tests/embed/embed_threads | { grep -vE "^\[[0-9]+/[0-9]+\] " || true; }
# Any report fails the test: the children exit non-zero, and the parent counts them.
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" meson_test "$tsan_dir" --no-rebuild embed-threads

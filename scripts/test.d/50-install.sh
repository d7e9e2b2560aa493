# 50-install -- meson install into a temporary prefix; examples/example.c built with pkg-config against it, run, checked.
need_pkgs gcc g++ pkg-config binutils
failed=
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
setup_build "$tmp/build" --prefix="$prefix" --werror -Dbench=disabled -Dtests=false
meson install -C "$tmp/build" --quiet >/dev/null
pc=$(find "$prefix" -name tmk.pc | head -n 1)
[ -n "$pc" ] || { echo "no tmk.pc under $prefix"; exit 1; }
libdir=$(dirname "$(dirname "$pc")")
export PKG_CONFIG_PATH=$(dirname "$pc")

check "installed tmk.h, libtmk.a, libtmk.so and tmk.pc" \
  test -f "$prefix/include/tmk.h" -a -f "$libdir/libtmk.a" -a -e "$libdir/libtmk.so" -a -f "$pc" || failed=1
# The README's command, verbatim apart from the paths.
check "cc example.c \$(pkg-config --cflags --libs tmk)" \
  cc examples/example.c $(pkg-config --cflags --libs tmk) -o "$tmp/example" || failed=1
check "example.c is warning-free C11" \
  cc -std=c11 -Wall -Wextra -Werror -pedantic -c examples/example.c $(pkg-config --cflags tmk) -o "$tmp/example.o" || failed=1
check "the header compiles as C++17" \
  sh -c "printf '#include <tmk.h>\nint main() { return tmk_isa_name(TMK_ISA_SCALAR)[0] != 115; }\n' |
         g++ -std=c++17 -Wall -Wextra -Werror -x c++ - $(pkg-config --cflags --libs tmk) -o '$tmp/cxx' &&
         LD_LIBRARY_PATH='$libdir' '$tmp/cxx'" || failed=1

exports_only_tmk() {
  local other
  other=$(nm -D --defined-only "$libdir/libtmk.so" | awk 'NF >= 3 { print $3 }' | grep -v '^tmk_' || true)
  [ -z "$other" ] || { echo "      exported: $other"; return 1; }
}
check "libtmk.so exports only tmk_ symbols" exports_only_tmk || failed=1
check "example runs against the installed libtmk.so" \
  sh -c "LD_LIBRARY_PATH='$libdir' ldd '$tmp/example' | grep -q '$libdir/libtmk.so'" || failed=1

# The example's numbers against Catmull-Rom written out independently (its classic polynomial form,
# in awk's double precision), from the points the example prints: direct and batched within float
# rounding, the table within its interpolation error, batched equal to direct digit for digit.
verify_example() {
  LD_LIBRARY_PATH=$libdir "$tmp/example" > "$tmp/out.txt" || { cat "$tmp/out.txt"; return 1; }
  awk '
    function cr(p0, p1, p2, p3, t) {
      return 0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t + (3 * p1 - p0 - 3 * p2 + p3) * t * t * t)
    }
    function off(a, b, tol) { d = a - b; if (d < 0) d = -d; return d > tol }
    function bad(msg) { print "      " msg ": " $0; errs++ }
    /^points x:/ { for (i = 3; i <= NF; i++) X[i - 3] = $i; nx = NF - 2 }
    /^points y:/ { for (i = 3; i <= NF; i++) Y[i - 3] = $i; ny = NF - 2 }
    /^overlapping output: .*\(status 3\)$/ { overlap = 1 }
    NF == 7 && $1 ~ /^[0-9]+$/ {
      s = $1; t = $2; rows++; seen[s] = 1
      if (s + 3 >= nx) { bad("segment out of range"); next }
      ex = cr(X[s], X[s + 1], X[s + 2], X[s + 3], t)
      ey = cr(Y[s], Y[s + 1], Y[s + 2], Y[s + 3], t)
      if ($3 != $4) bad("batched x differs from direct x")
      if (off($3, ex, 1e-5) || off($5, ey, 1e-5)) bad("direct/batched off Catmull-Rom (" ex ", " ey ")")
      if (off($6, ex, 1e-4) || off($7, ey, 1e-4)) bad("table off Catmull-Rom (" ex ", " ey ")")
    }
    END {
      if (nx < 4 || nx != ny) { print "      no points line"; errs++ }
      for (s = 0; s + 3 < nx; s++) if (!seen[s]) { print "      no samples of segment " s; errs++ }
      if (!overlap) { print "      no refused overlapping call (status 3)"; errs++ }
      exit errs > 0
    }' "$tmp/out.txt"
}
check "example output matches an independent Catmull-Rom" verify_example || failed=1
# Every check above ran; the stage fails if any did.
[ -z "${failed:-}" ]

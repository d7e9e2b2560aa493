# 50-install -- the README's install recipe (lib.sh install_tmk, shared with 63-embed): what it installs and exports,
# then examples/example.c built the ways README gives with pkg-config (shared, and static without libtmk.so), run, checked.
need_pkgs gcc g++ pkg-config binutils
failed=
install_tmk
prefix=$TMK_PREFIX
libdir=$TMK_LIBDIR
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PKG_CONFIG_PATH=$TMK_PC_DIR

check "installed tmk.h, libtmk.a, libtmk.so and tmk.pc" \
  test -f "$prefix/include/tmk.h" -a -f "$libdir/libtmk.a" -a -e "$libdir/libtmk.so" -a -f "$TMK_PC_DIR/tmk.pc" || failed=1

exports() {
  nm -D --defined-only "$libdir/libtmk.so" | awk 'NF >= 3 { print $3 }' | sort > "$tmp/exported"
  sed -n 's/^TMK_API [^(]*[ *]\(tmk_[a-z0-9_]*\)(.*/\1/p' include/tmk.h | sort > "$tmp/declared"
  local other
  other=$(grep -v '^tmk_' "$tmp/exported" || true)
  [ -z "$other" ] || { echo "      exported, not tmk_: $other"; return 1; }
  diff "$tmp/declared" "$tmp/exported" > "$tmp/exports.diff" ||
    { sed 's/^/      /' "$tmp/exports.diff"; echo "      (<: declared TMK_API, not exported; >: exported, not declared)"; return 1; }
  echo "      $(wc -l < "$tmp/exported") symbols, all tmk_, all declared TMK_API in tmk.h"
}
check "libtmk.so exports exactly the TMK_API functions of tmk.h" exports || failed=1

# README's commands, verbatim apart from the file names (app.c there, examples/example.c here): the
# check that README still says them keeps the two from drifting apart.
setup_cmd="meson setup build -Dtests=false -Dbench=disabled"
shared_flags="\$(pkg-config --cflags --libs tmk)"
static_flags="\$(pkg-config --cflags --libs-only-L tmk) -Wl,-Bstatic -ltmk -Wl,-Bdynamic -lm"
in_readme() {
  local s
  for s in "$setup_cmd" "cc app.c $shared_flags" "cc app.c $static_flags"; do
    grep -qF -- "$s" README.md || { echo "      README lacks: $s"; return 1; }
  done
}
check "README gives the install, pkg-config and static-link commands tested here" in_readme || failed=1
check "cc example.c $shared_flags" \
  cc examples/example.c $(pkg-config --cflags --libs tmk) -o "$tmp/example" || failed=1
check "example runs against the installed libtmk.so" \
  sh -c "LD_LIBRARY_PATH='$libdir' ldd '$tmp/example' | grep -q '$libdir/libtmk.so'" || failed=1
# (ldd into a variable: grep -q quitting early would make a pipeline fail under pipefail)
static_link() {
  cc examples/example.c $(pkg-config --cflags --libs-only-L tmk) -Wl,-Bstatic -ltmk -Wl,-Bdynamic -lm \
    -o "$tmp/example_static" || return 1
  local deps
  deps=$(LD_LIBRARY_PATH=$libdir ldd "$tmp/example_static")
  ! grep -q libtmk <<< "$deps" || { echo "      still needs libtmk.so:"; grep libtmk <<< "$deps"; return 1; }
}
check "cc example.c $static_flags: no libtmk.so dependency" static_link || failed=1
check "example.c is warning-free C11" \
  cc -std=c11 -Wall -Wextra -Wmissing-braces -Werror -pedantic -c examples/example.c $(pkg-config --cflags tmk) -o "$tmp/example.o" || failed=1
# tmk_knots_f32 is a struct holding an array: {a, b, c, d} warns under -Wmissing-braces, {{a, b, c, d}} does not.
check "README initialises knots with {{k0, k1, k2, k3}}" \
  bash -c '! grep -nE "tmk_knots_f(32|64) +[a-z_0-9]+ *= *\{[^{]" README.md' || failed=1
check "the header compiles as C++17" \
  sh -c "printf '#include <tmk.h>\nint main() { return tmk_isa_name(TMK_ISA_SCALAR)[0] != 115; }\n' |
         g++ -std=c++17 -Wall -Wextra -Werror -x c++ - $(pkg-config --cflags --libs tmk) -o '$tmp/cxx' &&
         LD_LIBRARY_PATH='$libdir' '$tmp/cxx'" || failed=1
# TMK_NONNULL: a NULL that tmk.h says must never be passed is a compile-time warning (-Wall).
nonnull_warns() {
  printf '#include <tmk.h>\ndouble f(void) { return tmk_basis_derivative(NULL).m[1][0]; }\n' > "$tmp/nonnull.c"
  cc -std=c11 -Wall -c "$tmp/nonnull.c" $(pkg-config --cflags tmk) -o "$tmp/nonnull.o" > "$tmp/nonnull.log" 2>&1 || return 1
  grep -q "Wnonnull" "$tmp/nonnull.log" || { echo "      no -Wnonnull warning for tmk_basis_derivative(NULL)"; return 1; }
}
check "tmk_basis_derivative(NULL) warns (-Wnonnull)" nonnull_warns || failed=1

# The example's numbers against Catmull-Rom written out independently (its classic polynomial form,
# in awk's double precision), from the points the example prints: direct and batched within float
# rounding, the table within its interpolation error, batched equal to direct digit for digit.
verify_example() {
  LD_LIBRARY_PATH=$libdir "$1" > "$tmp/out.txt" || { cat "$tmp/out.txt"; return 1; }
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
check "example output matches an independent Catmull-Rom" verify_example "$tmp/example" || failed=1
check "static example output matches it too" verify_example "$tmp/example_static" || failed=1
# Every check above ran; the stage fails if any did.
[ -z "${failed:-}" ]

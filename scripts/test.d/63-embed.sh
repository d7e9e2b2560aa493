# 63-embed -- tmk as users embed it: soname and version; a meson subproject, CMake find_package and a C++17 program, each built and run in a temporary directory.
# after: 50-install (lib.sh install_tmk: one install, made by the first of the two)
# (The pkg-config C consumer and the exports are 50-install's; both stages use lib.sh's install_tmk.)
need_pkgs gcc g++ cmake make binutils  # cmake's default generator needs make
failed=
install_tmk  # lib.sh: the install 50-install checks (files, exports), made once per test command
prefix=$TMK_PREFIX
emb=$(mktemp -d)
trap 'rm -rf "$emb"' EXIT
version=$(meson introspect --projectinfo "$TMK_INSTALL_BUILD" | sed -n 's/.*"version": *"\([^"]*\)".*/\1/p')
so=$TMK_LIBDIR/libtmk.so.$version
[ -n "$version" ] && [ -f "$so" ] || { echo "no libtmk.so.$version in $TMK_LIBDIR"; exit 1; }
libdir=$TMK_LIBDIR
cp -r tests/embed/consumers/. "$emb/"

soname() {
  local got major=${version%%.*}
  got=$(readelf -d "$so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
  [ "$got" = "libtmk.so.$major" ] || { echo "      soname '$got', want libtmk.so.$major"; return 1; }
  [ "$(readlink "$libdir/libtmk.so.$major")" = "libtmk.so.$version" ] &&
    [ "$(readlink "$libdir/libtmk.so")" = "libtmk.so.$major" ] ||
    { ls -l "$libdir"/libtmk.so*; return 1; }
}
check "soname libtmk.so.${version%%.*}, file libtmk.so.$version, dev symlinks" soname || failed=1

versions() {
  printf '#include <stdio.h>\n#include <tmk.h>\nint main(void) { printf("%%s %%d.%%d.%%d %%d\\n", tmk_version(), TMK_VERSION_MAJOR, TMK_VERSION_MINOR, TMK_VERSION_PATCH, TMK_VERSION); return 0; }\n' \
    > "$emb/version.c"
  cc -std=c11 "$emb/version.c" -I"$prefix/include" -L"$libdir" -ltmk -Wl,-rpath,"$libdir" -o "$emb/version" || return 1
  local got want
  got=$("$emb/version")
  want="$version $version $(echo "$version" | awk -F. '{ print $1 * 10000 + $2 * 100 + $3 }')"
  [ "$got" = "$want" ] || { echo "      tmk_version, macros, TMK_VERSION: '$got', meson project version gives '$want'"; return 1; }
}
check "tmk_version() = TMK_VERSION_MAJOR.MINOR.PATCH = meson's $version" versions || failed=1

# (a) meson subproject: the consumer's subprojects/tmk is this source tree; fallback forced, so a
# tmk installed on the system cannot stand in for it.
subproject() {
  mkdir -p "$emb/meson-subproject/subprojects"
  ln -s "$TMK_ROOT" "$emb/meson-subproject/subprojects/tmk"
  meson setup "$emb/meson-subproject/build" "$emb/meson-subproject" --force-fallback-for=tmk \
    > "$emb/sub.log" 2>&1 && ninja -C "$emb/meson-subproject/build" >> "$emb/sub.log" 2>&1 ||
    { tail -20 "$emb/sub.log"; return 1; }
  grep -q "Executing subproject tmk" "$emb/sub.log" || { echo "      tmk was not built as a subproject"; return 1; }
  "$emb/meson-subproject/build/consumer" | sed 's/^/      /'
  [ "${PIPESTATUS[0]}" -eq 0 ]
}
check "meson project with dependency('tmk', fallback: ['tmk', 'tmk_dep'])" subproject || failed=1

# (b) CMake: find_package(tmk) against the install, shared and static; a version it does not
# satisfy must fail; the prefix moved elsewhere must still work (paths relative to the config).
cmake_consumer() {
  local dir=$1 pre=$2
  cmake -S "$emb/cmake" -B "$dir" -DCMAKE_PREFIX_PATH="$pre" > "$dir.log" 2>&1 &&
    cmake --build "$dir" >> "$dir.log" 2>&1 || { tail -20 "$dir.log"; return 1; }
  grep -q -- "-- tmk $version: $pre/include" "$dir.log" || { echo "      found the wrong tmk:"; grep -- "-- tmk" "$dir.log"; return 1; }
  "$dir/consumer" | sed 's/^/      /'
  [ "${PIPESTATUS[0]}" -eq 0 ] || return 1
  "$dir/consumer_static" > /dev/null || { echo "      consumer_static failed"; return 1; }
  # (ldd into a variable: grep -q quitting early would make a pipeline fail under pipefail)
  local deps
  deps=$(ldd "$dir/consumer")
  grep -q "$pre/.*libtmk.so.${version%%.*}" <<< "$deps" || { echo "      consumer is not linked to $pre's libtmk.so"; return 1; }
  deps=$(ldd "$dir/consumer_static")
  ! grep -q libtmk <<< "$deps" || { echo "      consumer_static needs libtmk.so"; return 1; }
}
check "CMake project with find_package(tmk) (tmk::tmk, tmk::tmk_static)" cmake_consumer "$emb/cmake-build" "$prefix" || failed=1
too_new() {
  ! cmake -S "$emb/cmake" -B "$emb/cmake-new" -DCMAKE_PREFIX_PATH="$prefix" \
    -DTMK_WANT_VERSION="$(( ${version%%.*} + 1 )).0" > "$emb/cmake-new.log" 2>&1 &&
    grep -q "that is compatible" "$emb/cmake-new.log"
}
check "find_package(tmk $(( ${version%%.*} + 1 )).0) is refused by tmkConfigVersion.cmake" too_new || failed=1
cp -a "$prefix" "$emb/moved"
check "find_package(tmk) from a moved prefix" cmake_consumer "$emb/cmake-moved" "$emb/moved" || failed=1

# (c) C++17: tmk.h as a C++ header, strict flags.
cxx_consumer() {
  g++ -std=c++17 -Wall -Wextra -Werror -pedantic "$emb/cxx/main.cpp" -I"$prefix/include" \
    -L"$libdir" -ltmk -Wl,-rpath,"$libdir" -o "$emb/cxx/consumer" || return 1
  "$emb/cxx/consumer" | sed 's/^/      /'
  [ "${PIPESTATUS[0]}" -eq 0 ]
}
check "C++17 program (g++ -std=c++17 -Wall -Wextra -Werror -pedantic)" cxx_consumer || failed=1
[ -z "${failed:-}" ]

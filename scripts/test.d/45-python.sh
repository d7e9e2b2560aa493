# 45-python -- the Python module: pip install into a fresh venv (Debian packages only, offline), then its pytest suite against the C library (ctypes) and the README's Python example.
# after: 10-native (its programs, or its libtmk.so: lib.sh native_build)
. python/venv.sh
t0=$(date +%s)
need_pkgs "${TMK_PYTHON_PKGS[@]}"
failed=
# What the tests hold the pip-installed module to, bit for bit, through ctypes: 10-native's
# libtmk.so (a release build, -O3, warnings as errors: lib.sh native_build). The module's own
# sources compile with warnings as errors in build/test-python (-Dpython=enabled), only as far as
# their objects: the library's objects there would be 10-native's again, and the module that the
# tests import is the one pip builds and links.
t1=$(date +%s)
native_build
setup_build build/test-python --werror -Dtests=false -Dbench=disabled -Dpython=enabled -- build.ninja
mapfile -t py_objects < <(ninja -C build/test-python -t targets all | sed -n 's/^\(python\/[^:]*\.c\.o\): .*/\1/p')
[ "${#py_objects[@]}" -gt 0 ] || { echo "45-python: no module objects in build/test-python"; exit 1; }
check "the module's sources compile with warnings as errors (${#py_objects[@]} files)" \
  ninja_build build/test-python "${py_objects[@]}" || failed=1
t2=$(date +%s)
libtmk=$TMK_ROOT/build/test-native/libtmk.so
venv=$TMK_ROOT/build/python-venv
py=$venv/bin/python

check "python3 -m venv --system-site-packages + pip install --no-build-isolation . (offline)" \
  tmk_python_venv "$venv" build/test-python/pip.log || exit 1
t3=$(date +%s)

wheel_files() {
  local files other
  files=$("$venv/bin/pip" show -f tmk | sed -n 's/^  //p')
  other=$(grep -vE '^tmk-[0-9.]+\.dist-info/|^tmk\.cpython-[^/]*\.so$' <<< "$files" || true)
  [ -z "$other" ] || { echo "      installed besides the module: $other"; return 1; }
  grep -qE '^tmk\.cpython-[^/]*\.so$' <<< "$files" || { echo "      no module installed: $files"; return 1; }
}
check "the wheel carries only the module (no libtmk, headers, pkg-config or CMake files)" wheel_files || failed=1

exports() {
  local so syms
  so=$("$py" -c 'import tmk; print(tmk.__file__)') || return 1
  syms=$(nm -D --defined-only "$so" | awk 'NF >= 3 { print $3 }')
  [ "$syms" = "PyInit_tmk" ] || { echo "      exported: $syms"; return 1; }
}
check "the module exports only PyInit_tmk (tmk linked in statically, hidden)" exports || failed=1

version=$(meson introspect --projectinfo build/test-python | sed -n 's/.*"version": *"\([^"]*\)".*/\1/p')
check "import tmk in the venv; tmk.__version__ == $version" \
  sh -c "cd / && '$py' -c 'import tmk, sys; sys.exit(tmk.__version__ != \"$version\")'" || failed=1

# The README's Python example, verbatim: the first python block of its "## Python" section.
readme_example() {
  local ex=build/test-python/readme_example.py
  awk '/^## Python/ { s = 1; next } s && /^## / { exit } s && /^```python/ { b = 1; next } b && /^```/ { exit } b' \
    README.md > "$ex"
  [ -s "$ex" ] || { echo "      no python block in README's Python section"; return 1; }
  (cd build/test-python && "$py" readme_example.py) | sed 's/^/      /'
  [ "${PIPESTATUS[0]}" -eq 0 ]
}
check "README's Python example runs" readme_example || failed=1

# pytest's counts join the tallies; its exit status decides.
log=build/test-python/pytest.log
t4=$(date +%s)
TMK_LIBTMK=$libtmk TMK_PYTHON_VENV=$venv "$py" -m pytest python/tests -q -p no:cacheprovider -rfEs \
  > "$log" 2>&1 && rc=0 || rc=$?
{ grep -vE '^\.|^\[|^$' "$log" || true; } | tail -40
summary=$(tail -1 "$log")
echo "pytest: $summary"
p=$(grep -oE '[0-9]+ passed' <<< "$summary" | grep -oE '[0-9]+' || echo 0)
f=$(( $(grep -oE '[0-9]+ failed' <<< "$summary" | grep -oE '[0-9]+' || echo 0) + $(grep -oE '[0-9]+ errors?' <<< "$summary" | grep -oE '[0-9]+' || echo 0) ))
tally "$p" "$f"
echo "45-python: packages $((t1 - t0)) s, C library $((t2 - t1)) s, venv + pip install $((t3 - t2)) s, pytest $(( $(date +%s) - t4 )) s"
[ "$rc" -eq 0 ] && [ "$p" -gt 0 ] || failed=1
[ -z "${failed:-}" ]

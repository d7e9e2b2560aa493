# venv.sh -- the README's Python install route as a function, for scripts/test.d/45-python.sh and scripts/bench.sh. Sourced after scripts/lib.sh.

# The Debian packages the module's build, tests, example and bench need.
TMK_PYTHON_PKGS=(gcc python3-dev python3-venv python3-pip python3-numpy python3-scipy python3-pytest
                 python3-mesonpy python3-dask python3-distributed binutils)

# tmk_python_venv DIR LOG -- a fresh venv in DIR that sees Debian's packages, with this tree's
# module pip-installed into it offline (the README's commands, with /usr/bin/python3: another
# python3 earlier on PATH would not see Debian's numpy). pip's output goes to LOG.
tmk_python_venv() {
  local dir=$1 log=$2
  rm -rf "$dir"
  /usr/bin/python3 -m venv --system-site-packages "$dir" || return 1
  # PIP_NO_INDEX: fail at once, rather than retry for minutes, if anything wanted the network
  ( cd "$TMK_ROOT" && PIP_NO_INDEX=1 "$dir/bin/pip" install --no-build-isolation . ) > "$log" 2>&1 ||
    { tail -30 "$log"; return 1; }
}

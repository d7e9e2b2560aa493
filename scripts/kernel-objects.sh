# kernel-objects.sh -- what insn-count.sh and mca.sh share: their packages and the two release builds whose kernel objects they read.
# Sourced after lib.sh, from the root of the tree. Sets KO_BUILD and KO_BUILD_ARM.

# kernel_objects [EXTRA PACKAGES...] -- installs what is missing (gcc with libc6-dev, meson, ninja,
# binutils, the AArch64 cross toolchain with qemu-user, which meson's sanity check of a cross file with
# an exe_wrapper runs, Debian's python3, and the extra packages), then builds the library twice
# with -Dtests=false -Dbench=disabled -Dbuildtype=release: native x86-64 (sse2, avx2, avx512) in
# TMK_INSN_BUILD (default build/insn) and cross AArch64 with cross/aarch64-linux-gnu.ini (neon) in
# TMK_INSN_BUILD_ARM (default build/insn-aarch64). TMK_INSN_JOBS (default 2) caps ninja's jobs.
# TMK_INSN_CONFIGURED=1: the two directories are release trees the caller configured (any other
# options); only their kernel libraries are built, nothing is configured.
kernel_objects() {
  need_pkgs gcc libc6-dev meson ninja-build binutils gcc-aarch64-linux-gnu binutils-aarch64-linux-gnu \
    libc6-dev-arm64-cross qemu-user python3 "$@"
  KO_BUILD=${TMK_INSN_BUILD:-build/insn}
  KO_BUILD_ARM=${TMK_INSN_BUILD_ARM:-build/insn-aarch64}
  local opts=(-Dtests=false -Dbench=disabled -Dbuildtype=release)
  # setup_build runs a bare "ninja -C DIR": a function of the same name caps its jobs (shared machines).
  ninja() { command ninja -j"${TMK_INSN_JOBS:-2}" "$@"; }
  if [ -n "${TMK_INSN_CONFIGURED:-}" ]; then
    # Trees configured by the caller (35-mca: 10-native's and 40-aarch64's release builds, whose
    # kernel objects are these byte for byte): only their kernel libraries are brought up to date.
    ko_kernels "$KO_BUILD" && ko_kernels "$KO_BUILD_ARM"
  else
    setup_build "$KO_BUILD" "${opts[@]}" >&2 || ko_failed "$KO_BUILD"
    setup_build "$KO_BUILD_ARM" --cross-file cross/aarch64-linux-gnu.ini "${opts[@]}" >&2 || ko_failed "$KO_BUILD_ARM"
  fi
  unset -f ninja
}

# ko_kernels DIR -- build the kernel libraries (libtmk_kernels_ISA.a) of the configured tree DIR.
ko_kernels() {
  local targets
  targets=$(command ninja -C "$1" -t targets all 2>/dev/null | sed -n 's/^\(libtmk_kernels_[a-z0-9]*\.a\): .*/\1/p')
  [ -n "$targets" ] || { echo "kernel-objects: no kernel libraries in $1 (not a configured tree?)" >&2; exit 1; }
  ninja_build "$1" $targets >&2 || ko_failed "$1"
}

# setup_build sends meson's messages to /dev/null: say where the build stopped.
ko_failed() {
  echo "kernel-objects: building $1 failed; the end of its meson log:" >&2
  tail -n 15 "$1/meson-logs/meson-log.txt" >&2 2>/dev/null || true
  exit 1
}

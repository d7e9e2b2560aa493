#!/bin/bash
# insn-count.sh -- recomputes the README table "Instructions per sample in the inner loops" from the built kernel objects.
#
# Run from anywhere:   bash scripts/insn-count.sh
# Installs what is missing and builds the kernel objects (scripts/kernel-objects.sh), then runs
# scripts/insn_count.py, which finds each kernel's loop in the disassembly (scripts/tmk_loops.py
# says how) and prints the markdown table in the README's shape followed by the loops it counted.
#
# Environment: TMK_INSN_BUILD (default build/insn) and TMK_INSN_BUILD_ARM (default
# build/insn-aarch64) pick the build directories, TMK_INSN_JOBS (default 2) the ninja jobs,
# TMK_INSN_VERBOSE=1 lists every loop of every function counted on stderr.
set -euo pipefail
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/kernel-objects.sh"
cd "$TMK_ROOT"
TMK_INSN_T0=$(date +%s)
kernel_objects
TMK_INSN_T_BUILT=$(date +%s)
export TMK_INSN_T0 TMK_INSN_T_BUILT
exec /usr/bin/python3 scripts/insn_count.py "$KO_BUILD" "$KO_BUILD_ARM"

# bench/meson.build -- tmk_bench, the google-benchmark harness; peer loops built with their own flags.
bench_opt = get_option('bench')
if not add_languages('cpp', required: bench_opt, native: false)
  subdir_done()
endif
benchmark_dep = dependency('benchmark', required: bench_opt)
if not benchmark_dep.found()
  subdir_done()
endif
cxx = meson.get_compiler('cpp')
cpp17 = ['cpp_std=c++17']

# Only the peers get -march flags: the harness and the library measure what they are built as.
# -march=native describes the build machine, so a cross build leaves the native peers at the
# host's default.
native_args = meson.is_cross_build() ? [] : cxx.get_supported_arguments('-march=native')
baseline_args = host_machine.cpu_family() == 'x86_64' ? ['-march=x86-64'] : []

peer_libs = []
foreach p : [['native', native_args], ['baseline', baseline_args]]
  peer_libs += static_library('tmk_peer_naive_' + p[0], 'peer_naive.cpp',
    cpp_args: ['-O3', '-DTMK_PEER_NAIVE=tmk_peer_naive_' + p[0]] + p[1],
    override_options: cpp17)
endforeach

# The curve rows' peers (issue 12): a user's loops, built as a user builds them: -O3
# -march=native and, as g++ in its default GNU mode does, contraction into FMA where it likes
# (the project's -ffp-contract=off would hold them to separate multiplies and adds).
peer_libs += static_library('tmk_peer_curve', 'peer_curve.cpp',
  cpp_args: ['-O3', '-ffp-contract=fast'] + native_args,
  override_options: cpp17)

# Issue 13's peer: the arc-length code a user writes without tmk, in C, -O3 -march=native.
peer_libs += static_library('tmk_peer_arclen', 'peer_arclen.c',
  c_args: ['-O3', '-ffp-contract=fast'] + (meson.is_cross_build() ? [] : cc.get_supported_arguments('-march=native')))

bench_args = []
# Issue 14's yardsticks: plain intrinsics kernels built once per x86 vector ISA with that ISA's
# flags (the harness calls the avx512 build only where tmk_isa_available says it runs).
if host_machine.cpu_family() == 'x86_64' or host_machine.cpu_family() == 'x86'
  foreach y : [['avx2', ['-mavx2', '-mfma']], ['avx512', ['-DTMK_YARD_AVX512', '-mavx512f', '-mfma']]]
    peer_libs += static_library('tmk_yard_' + y[0], 'yardstick.cpp',
      cpp_args: ['-O3'] + y[1],
      override_options: cpp17)
  endforeach
  bench_args += '-DTMK_BENCH_HAVE_YARD'
endif
bench_deps = [tmk_testing_dep, benchmark_dep]
glm_dep = dependency('glm', required: false)
if not glm_dep.found() and cxx.has_header('glm/gtx/spline.hpp')
  glm_dep = declare_dependency()
endif
if glm_dep.found()
  # The project builds C++ with -ffp-contract=off; glm's loop gets back what a user's plain
  # `g++ -O3 -march=native` gives it: GCC's default for C++ in GNU mode (gnu++17, g++'s default)
  # is -ffp-contract=fast, a*b+c fused into FMA wherever it likes. This target's -std=c++17 is ISO
  # mode, whose default would be off, so say fast explicitly; it comes after the project's flag
  # and wins.
  peer_libs += static_library('tmk_peer_glm', 'peer_glm.cpp',
    cpp_args: ['-O3', '-ffp-contract=fast'] + native_args,
    dependencies: glm_dep,
    override_options: cpp17)
  bench_args += '-DTMK_BENCH_HAVE_GLM'
  bench_deps += glm_dep
endif

# tests/contract.h is the one statement of tmk.h's accuracy contract: the rows' checks and the
# accuracy report ask it (bench/oracle.hpp) instead of restating a bound.
contract_inc = include_directories('../tests')

# A row family a file (family_*.cpp, listed in matrix.cpp); the report a part a file.
tmk_bench = executable('tmk_bench',
  'main.cpp', 'row.cpp', 'model.cpp', 'results.cpp', 'run.cpp', 'interleave.cpp', 'matrix.cpp',
  'family_strategies.cpp', 'family_targets.cpp', 'family_splines.cpp', 'family_curves.cpp', 'family_arclen.cpp',
  'report.cpp', 'tables.cpp', 'tables_curves.cpp', 'tables_arclen.cpp', 'arclen_check.c', 'tradeoff.cpp', 'targets.cpp', 'json.cpp', 'format.cpp',
  'cpu.cpp', 'counts.cpp', 'limits.cpp',
  cpp_args: bench_args,
  include_directories: contract_inc,
  dependencies: bench_deps,
  link_with: peer_libs,
  override_options: cpp17)

# Create's cost in two builds of the shared library, interleaved in one process (README, issue 13):
# it loads both with dlopen, so it links neither.
executable('tmk_ab_create', 'ab_create.c',
  include_directories: inc,
  dependencies: [cc.find_library('dl', required: false), cc.find_library('m', required: false)])
# u at length and sampling by length in two builds, the same way (README, issue 13).
executable('tmk_ab_sample', 'ab_sample.c',
  include_directories: inc,
  dependencies: [cc.find_library('dl', required: false)])

# tests/meson.build -- the test programs, all on one harness (harness.c) and one oracle (contract.h): check (once per ISA), curves, curve_obj and arclen (once per fusedness group), basis, errors (+ its bad-input table, curve cases included), isa_env, fused_model, contract, curve_ref, stream (once per ISA), reach.
# The ISAs this host CPU family can have; each gets its own check test, which skips (exit 77) when
# this machine cannot run it.
test_cpu = host_machine.cpu_family()
if test_cpu == 'x86_64' or test_cpu == 'x86'
  test_isas = ['scalar', 'sse2', 'avx2', 'avx512']
elif test_cpu == 'aarch64'
  test_isas = ['scalar', 'neon']
else
  test_isas = ['scalar']
endif
# The ISAs this build compiled in (fewer with -Ddispatch=native); the programs compare them, and
# their own cpuid, with tmk_isa_available.
test_built = ','.join(is_variable('isa_flags') ? isa_flags.keys() : test_isas)
test_args = ['-DTMK_TEST_BUILT="' + test_built + '"']
# A clean TMK_ISA for the tests that do not set it themselves.
test_env = {'TMK_ISA': ''}
# The one harness every test program links (harness.h: reports, counts, the ISA loop, guards,
# canaries) and the one oracle it judges values by (contract.h); tmk.h's headers only, so the
# embedding programs in tests/embed use it too, each with the libtmk it tests (static or shared).
tests_inc = include_directories('.')
harness_lib = static_library('tmk_test_harness', 'harness.c', c_args: test_args,
  dependencies: tmk_dep.partial_dependency(includes: true, compile_args: true))
harness_dep = declare_dependency(link_with: harness_lib, include_directories: tests_inc, dependencies: m_dep)

# meson starts tests by priority, highest first: the per-ISA programs before the short ones, the
# longest first among them (curve_obj, check, curves, arclen), and first of all the ISA they take
# longest on, so that no long program starts last while the other core idles: scalar natively (the
# other ISAs are faster), neon under qemu-aarch64 (40-aarch64 runs scalar at a quarter of its cases).
long_isa = host_machine.cpu_family() == 'aarch64' ? 'neon' : 'scalar'
# curves, arclen and curve_obj run the named ISA and then every other available ISA of its
# fusedness group (tmk.h: scalar = sse2, avx2 = avx512 = neon), each in full, and compare their
# bits. A test per ISA would run each group once per member: curve_obj --isa sse2 did exactly
# what curve_obj --isa scalar did, in the other order (in 20-sanitize, 30 s of its 99 s of
# tests). So these programs get one test per group, named after the group's first ISA built
# here (the others run inside it, and skip with it where the CPU cannot run the group).
built_isas = is_variable('isa_flags') ? isa_flags.keys() : test_isas
group_isas = []
foreach fused : [false, true]
  lead = ''
  foreach isa : test_isas
    if lead == '' and ((isa in ['avx2', 'avx512', 'neon']) == fused) and isa in built_isas
      lead = isa
    endif
  endforeach
  if lead != ''
    group_isas += lead
  endif
endforeach
# check.c drives check_prec.c, built once for float and once for double.
check_prec = []
foreach p : ['0', '1']
  check_prec += static_library('check_prec' + p, 'check_prec.c', c_args: test_args + ['-DTH_F64=' + p],
    dependencies: [tmk_testing_dep, harness_dep])
endforeach
check_exe = executable('check', 'check.c', c_args: test_args, link_with: check_prec,
  dependencies: [tmk_testing_dep, harness_dep])
foreach isa : test_isas
  test('check-' + isa, check_exe, args: ['--isa', isa], env: test_env, timeout: 300,
    suite: 'check', priority: (isa == long_isa ? 10 : 5) + 2)
endforeach

# The float64 entry points and whole splines (f32 and f64), one test per fusedness group (above).
curves_exe = executable('curves', 'curves.c', dependencies: [tmk_testing_dep, harness_dep])
foreach isa : group_isas
  test('curves-' + isa, curves_exe, args: ['--isa', isa], env: test_env, timeout: 300,
    suite: 'curves', priority: (isa == long_isa ? 10 : 5) + 1)
endforeach

# Arc length and constant-speed sampling against a long double quadrature, one test per fusedness group.
arclen_exe = executable('arclen', 'arclen.c', dependencies: [tmk_testing_dep, harness_dep])
foreach isa : group_isas
  test('arclen-' + isa, arclen_exe, args: ['--isa', isa], env: test_env, timeout: 300,
    suite: 'arclen', priority: (isa == long_isa ? 10 : 5) + 1)
endforeach

# The fused ISAs against the body run over libm's fmaf/fma (vec_model.h), bit for bit: on AArch64
# neon is the only fused ISA, and nothing else would show that it really fuses.
fused_model_exe = executable('fused_model', 'fused_model.c', dependencies: [tmk_testing_dep, harness_dep])
test('fused_model', fused_model_exe, env: test_env)

basis_exe = executable('basis', 'basis.c', dependencies: [tmk_testing_dep, harness_dep])
test('basis', basis_exe, env: test_env)

errors_exe = executable('errors', 'errors.c', 'errors_calls.c', 'errors_curve.c', 'errors_table.c',
  dependencies: [tmk_testing_dep, harness_dep])
test('errors', errors_exe, env: test_env)
# The curve eval checks before and after the dispatch with TMK_ISA unavailable (errors_curve.c).
test('errors-curve-unsupported', errors_exe, args: ['--curve-unsupported'], env: {'TMK_ISA': 'bogus'}, suite: 'curve')
# docs/bad-inputs.md is errors' own case list (errors --table); this fails when they drift apart.
test('bad-inputs-table', errors_exe, args: ['--check-table', meson.project_source_root() / 'docs' / 'bad-inputs.md'],
  env: test_env)

# TMK_ISA: each name (available or not here), junk, empty and unset; isa_env computes what must
# happen from --expect and its own cpuid, and checks that TMK_ISA really has the value given.
isa_env_exe = executable('isa_env', 'isa_env.c', c_args: test_args, dependencies: [tmk_testing_dep, harness_dep])
env_cases = []
foreach name : ['scalar', 'sse2', 'avx2', 'avx512', 'neon']
  env_cases += [[name, name, 'named:' + name, 'active']]
endforeach
env_cases += [
  ['eval-first-' + test_isas[-1], test_isas[-1], 'named:' + test_isas[-1], 'eval'],
  ['junk-bogus', 'bogus', 'unsupported', 'active'],
  ['junk-bogus-eval-first', 'bogus', 'unsupported', 'eval'],
  ['junk-upper-AVX2', 'AVX2', 'unsupported', 'active'],
  ['junk-trailing-space', 'avx2 ', 'unsupported', 'eval'],
  ['junk-leading-space', ' sse2', 'unsupported', 'active'],
  ['junk-prefix-avx', 'avx', 'unsupported', 'active'],
  ['junk-unknown', 'unknown', 'unsupported', 'eval'],
  ['junk-select-first', 'bogus', 'unsupported', 'select'],
  ['empty', '', 'best', 'active'],
  ['empty-eval-first', '', 'best', 'eval'],
]
foreach c : env_cases
  test('isa_env-' + c[0], isa_env_exe,
    args: ['--env', c[1], '--expect', c[2], '--built', test_built, '--first', c[3]],
    env: {'TMK_ISA': c[1]}, suite: 'isa_env')
endforeach
test('isa_env-unset', isa_env_exe, args: ['--unset', '--expect', 'best', '--built', test_built],
  suite: 'isa_env')

executable('isa_probe', 'isa_probe.c', dependencies: tmk_testing_dep)

# contract.h, the one oracle every checking program uses, can fail: just past the bound is rejected.
contract_test_exe = executable('contract_test', 'contract_test.c', dependencies: [tmk_testing_dep, harness_dep])
test('contract', contract_test_exe, env: test_env)

# Curves (tmk_curve): the long double model tests/curve_ref.h against other constructions.
curve_ref_exe = executable('curve_ref_test', 'curve_ref_test.c', dependencies: [tmk_testing_dep, harness_dep])
test('curve_ref', curve_ref_exe, env: test_env, suite: 'curve')
# Curve objects against that model, one test per fusedness group.
curve_obj_exe = executable('curve_obj', 'curve_obj.c', dependencies: [tmk_testing_dep, harness_dep])
foreach isa : group_isas
  test('curve_obj-' + isa, curve_obj_exe, args: ['--isa', isa], env: test_env, timeout: 300,
    suite: 'curve', priority: (isa == long_isa ? 10 : 5) + 3)
endforeach
# Curve bad inputs (tmk.h's order, the overlap rule) are errors' cases and rows (errors_curve.c).

# Every kernel kind and element type past TMK_STREAM_MIN_N, direct and single-channel batched
# (the streaming branches exist once per kind and type), per ISA like check.
stream_exe = executable('stream', 'stream.c', dependencies: [tmk_testing_dep, harness_dep])
foreach isa : test_isas
  test('stream-' + isa, stream_exe, args: ['--isa', isa], env: test_env, timeout: 300, suite: 'stream')
endforeach

# What ordinary calls cannot steer into: an allocation failing in tmk_lut_create or
# tmk_curve_create, a curve's coefficients as bench/ reads them, a tmk_isa_select landing while
# first use resolves, refusal on every entry point, a float spline's last segment.
# libtmk.a's calls to the allocator and getenv go through reach.c's wrappers (GNU ld --wrap).
reach_wrap = ['-Wl,--wrap=malloc', '-Wl,--wrap=calloc', '-Wl,--wrap=realloc', '-Wl,--wrap=aligned_alloc', '-Wl,--wrap=free', '-Wl,--wrap=getenv']
if cc.has_multi_link_arguments(reach_wrap)
  reach_exe = executable('reach', 'reach.c', dependencies: [tmk_testing_dep, harness_dep], link_args: reach_wrap)
  foreach c : [['nomem', test_env], ['coefficients', test_env], ['select-first', test_env],
               ['unsupported', {'TMK_ISA': 'bogus'}], ['spline-end', test_env]]
    test('reach-' + c[0], reach_exe, args: [c[0]], env: c[1], suite: 'reach')
  endforeach
endif

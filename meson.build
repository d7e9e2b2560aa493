# meson.build -- libtmk: shared code without -m flags, one static library of objects per kernel ISA.
project('tmk', 'c',
  version: '0.2.0',
  license: 'MIT',
  meson_version: '>= 1.0.0',
  default_options: ['c_std=c11', 'warning_level=2', 'buildtype=release', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
# Floating point is part of the contract: no silent contraction into FMA anywhere; kernels that
# mean FMA say so with intrinsics.
add_project_arguments('-ffp-contract=off', language: 'c')
if get_option('bench').allowed()
  add_languages('cpp', required: get_option('bench'), native: false)
endif
if meson.get_compiler('c').get_id() != 'msvc' and add_languages('cpp', required: false, native: false)
  add_project_arguments('-ffp-contract=off', language: 'cpp')
endif

inc = include_directories('include')
# Layers: kernels/ see only include/ and themselves (kernel_abi.h), src/ sees kernels/ too, and the
# programs that check and measure the library see src/testing.h on top (testing_inc).
kernels_inc = include_directories('include', 'kernels')
testing_inc = include_directories('include', 'kernels', 'src')
m_dep = cc.find_library('m', required: false)

# The ISAs this host architecture can have, best first, each with the flags its kernel file is
# built with and the predefined macros that show the compiler flags already guarantee it.
cpu = host_machine.cpu_family()
isa_list = []
if cpu == 'x86_64' or cpu == 'x86'
  isa_list = [
    ['avx512', ['-mavx512f', '-mavx512vl', '-mavx512dq', '-mfma'],
      'defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__) && defined(__FMA__)'],
    ['avx2', ['-mavx2', '-mfma'], 'defined(__AVX2__) && defined(__FMA__)'],
    ['sse2', ['-msse2'], 'defined(__SSE2__)'],
  ]
elif cpu == 'aarch64'
  isa_list = [['neon', [], 'defined(__aarch64__)']]
endif

isa_flags = {}
native_args = []
if get_option('dispatch') == 'native'
  # No detection: the scalar kernels and those of the best ISA the build's flags guarantee.
  foreach e : isa_list
    if isa_flags.keys().length() == 0 and cc.compiles('#if !(' + e[2] + ')\n#error not guaranteed\n#endif\n',
        args: get_option('c_args'), name: e[0] + ' guaranteed by c_args')
      isa_flags += {e[0]: []}
      native_args += '-DTMK_NATIVE_ISA=TMK_ISA_' + e[0].to_upper()
    endif
  endforeach
  if isa_flags.keys().length() == 0
    native_args += '-DTMK_NATIVE_ISA=TMK_ISA_SCALAR'
  endif
  native_args += '-DTMK_DISPATCH_NATIVE'
else
  foreach e : isa_list
    isa_flags += {e[0]: e[1]}
  endforeach
endif
# The scalar kernels stay one lane: left to the auto-vectorizer they become a second sse2 (on
# x86), and the scalar ISA is what the other ISAs are measured against.
isa_flags += {'scalar': cc.get_supported_arguments('-fno-tree-vectorize', '-fno-tree-slp-vectorize')}
summary('ISAs built', isa_flags.keys())

kernel_objects = []
have_args = []
foreach isa, flags : isa_flags
  kl = static_library('tmk_kernels_' + isa, 'kernels' / isa + '.c',
    c_args: flags,
    include_directories: kernels_inc,
    gnu_symbol_visibility: 'hidden')
  kernel_objects += kl.extract_all_objects(recursive: false)
  have_args += '-DTMK_HAVE_' + isa.to_upper()
endforeach

# The reference must stay literal scalar code: keep the vectorizers away from it.
ref_lib = static_library('tmk_reference', 'src/reference.c',
  c_args: cc.get_supported_arguments('-fno-tree-vectorize', '-fno-tree-slp-vectorize'),
  include_directories: kernels_inc,
  gnu_symbol_visibility: 'hidden')

# The arc-length builder's square roots are of non-negative sums or NaN and never set errno:
# without it they inline.
arclen_lib = static_library('tmk_arclen', 'src/curve_arclen.c', 'src/curve_arclen_api.c',
  c_args: cc.get_supported_arguments('-fno-math-errno') + have_args + native_args,
  include_directories: kernels_inc,
  gnu_symbol_visibility: 'hidden')

tmk_src = files('src/api.c', 'src/basis.c', 'src/cpu.c', 'src/curve.c', 'src/dispatch.c', 'src/kind.c',
  'src/lut.c')

# -Dpython=enabled builds the Python module, which links the static library in: its install (a
# wheel, through meson-python) must carry the module alone, so the C library's own install targets
# are off then.
python_only = get_option('python').enabled()

tmk_lib = both_libraries('tmk', tmk_src,
  objects: kernel_objects + ref_lib.extract_all_objects(recursive: false) + arclen_lib.extract_all_objects(recursive: false),
  c_args: have_args + native_args,
  include_directories: kernels_inc,
  dependencies: m_dep,
  gnu_symbol_visibility: 'hidden',
  version: meson.project_version(),
  soversion: '0',
  install: not python_only)

if not python_only
  install_headers('include/tmk.h')
endif

tmk_dep = declare_dependency(link_with: tmk_lib.get_static_lib(), include_directories: inc,
  dependencies: m_dep)
# White-box access (src/testing.h, kernels/) for tests, bench and fuzz, over the static library.
tmk_testing_dep = declare_dependency(link_with: tmk_lib.get_static_lib(), include_directories: testing_inc,
  dependencies: m_dep)
tmk_shared_dep = declare_dependency(link_with: tmk_lib.get_shared_lib(), include_directories: inc)
meson.override_dependency('tmk', tmk_dep)

pkg = import('pkgconfig')
if not python_only
  pkg.generate(tmk_lib.get_shared_lib(),
    name: 'tmk',
    filebase: 'tmk',
    description: 'Cubic curves in matrix form over structure-of-arrays batches, with SIMD dispatch',
    libraries_private: m_dep)
endif

# CMake package config, so that find_package(tmk) works against an install (templates in cmake/).
cmake_conf = configuration_data({
  'TMK_VERSION': meson.project_version(),
  'TMK_PREFIX': get_option('prefix'),
  'TMK_LIBDIR': get_option('libdir'),
  'TMK_INCLUDEDIR': get_option('includedir'),
  'TMK_DATADIR': get_option('datadir'),
  'TMK_STATIC_DEPS': m_dep.found() ? 'm' : '',
  'TMK_SIZEOF_VOID_P': cc.sizeof('void*'),
})
foreach f : ['tmkConfig.cmake', 'tmkConfigVersion.cmake']
  configure_file(input: 'cmake' / f + '.in', output: f, configuration: cmake_conf,
    install: not python_only, install_dir: get_option('datadir') / 'cmake' / 'tmk')
endforeach

if get_option('tests')
  subdir('tests')
  subdir('tests/embed')
endif
if get_option('bench').allowed()
  subdir('bench')
endif
if get_option('python').enabled()
  subdir('python')
endif

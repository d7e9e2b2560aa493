# meson.build -- libtmk: shared code without -m flags, one static library of objects per kernel ISA.
project('tmk', 'c',
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>= 1.0.0',
  default_options: ['c_std=c11', 'warning_level=2', 'buildtype=release', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
# Floating point is part of the contract: no silent contraction into FMA anywhere; kernels that
# mean FMA say so with intrinsics.
add_project_arguments('-ffp-contract=off', language: 'c')
if get_option('bench').allowed()
  add_languages('cpp', required: get_option('bench'))
endif
if meson.get_compiler('c').get_id() != 'msvc' and add_languages('cpp', required: false)
  add_project_arguments('-ffp-contract=off', language: 'cpp')
endif

inc = include_directories('include')
m_dep = cc.find_library('m', required: false)

# The ISAs this host architecture can have, each with the flags its kernel file is built with.
cpu = host_machine.cpu_family()
isa_flags = {'scalar': []}
if cpu == 'x86_64' or cpu == 'x86'
  isa_flags += {
    'sse2': ['-msse2'],
    'avx2': ['-mavx2', '-mfma'],
    'avx512': ['-mavx512f', '-mavx512vl', '-mavx512dq', '-mfma'],
  }
elif cpu == 'aarch64'
  isa_flags += {'neon': []}
endif

kernel_objects = []
have_args = []
foreach isa, flags : isa_flags
  kl = static_library('tmk_kernels_' + isa, 'kernels' / isa + '.c',
    c_args: flags,
    include_directories: inc,
    gnu_symbol_visibility: 'hidden')
  kernel_objects += kl.extract_all_objects(recursive: false)
  have_args += '-DTMK_HAVE_' + isa.to_upper()
endforeach

# The reference must stay literal scalar code: keep the vectorizers away from it.
ref_lib = static_library('tmk_reference', 'src/reference.c',
  c_args: cc.get_supported_arguments('-fno-tree-vectorize', '-fno-tree-slp-vectorize'),
  include_directories: inc,
  gnu_symbol_visibility: 'hidden')

tmk_src = files('src/api.c', 'src/basis.c', 'src/cpu.c', 'src/dispatch.c', 'src/kind.c', 'src/lut.c')

tmk_lib = both_libraries('tmk', tmk_src,
  objects: kernel_objects + ref_lib.extract_all_objects(recursive: false),
  c_args: have_args,
  include_directories: inc,
  dependencies: m_dep,
  gnu_symbol_visibility: 'hidden',
  version: meson.project_version(),
  soversion: '0',
  install: true)

install_headers('include/tmk.h')

tmk_dep = declare_dependency(link_with: tmk_lib.get_static_lib(), include_directories: inc,
  dependencies: m_dep)
tmk_shared_dep = declare_dependency(link_with: tmk_lib.get_shared_lib(), include_directories: inc)
meson.override_dependency('tmk', tmk_dep)

pkg = import('pkgconfig')
pkg.generate(tmk_lib.get_shared_lib(),
  name: 'tmk',
  filebase: 'tmk',
  description: 'Cubic curves in matrix form over structure-of-arrays batches, with SIMD dispatch',
  libraries_private: m_dep)

if get_option('tests')
  subdir('tests')
endif
if get_option('bench').allowed()
  subdir('bench')
endif

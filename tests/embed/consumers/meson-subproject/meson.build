# meson.build -- a project that embeds tmk as a meson subproject (subprojects/tmk), the way a user's project would.
project('tmk_subproject_consumer', 'c',
  default_options: ['c_std=c11', 'warning_level=3', 'werror=true'])
# tmk's own tests and benchmarks are of no use to a consumer; its warnings settings are its own.
tmk_dep = dependency('tmk', fallback: ['tmk', 'tmk_dep'],
  default_options: ['tests=false', 'bench=disabled'])
m_dep = meson.get_compiler('c').find_library('m', required: false)
consumer = executable('consumer', 'main.c', dependencies: [tmk_dep, m_dep])
test('consumer', consumer)

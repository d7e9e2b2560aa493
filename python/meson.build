# python/meson.build -- the Python extension module tmk (-Dpython=enabled): the C library linked in statically, only PyInit_tmk exported.
py = import('python').find_installation(pure: false)
# numpy's headers, from the numpy of the Python that builds (in a venv with
# --system-site-packages, Debian's python3-numpy). As -I, not include_directories(): meson refuses
# an absolute path inside the source tree, where a venv's own numpy may live.
numpy_inc = run_command(py, ['-c', 'import numpy; print(numpy.get_include())'], check: false)
if numpy_inc.returncode() != 0
  error('-Dpython=enabled needs numpy for ' + py.full_path() + ' (Debian: python3-numpy):\n' + numpy_inc.stderr())
endif

py.extension_module('tmk',
  'module.c', 'args.c', 'basis.c', 'eval.c', 'curve.c',
  c_args: ['-I' + numpy_inc.stdout().strip()],
  dependencies: [tmk_dep, py.dependency()],
  gnu_symbol_visibility: 'hidden',
  # the static library's TMK_API symbols are default-visibility: keep them out of the module's
  # dynamic symbol table, so that it cannot clash with (or stand in for) a libtmk.so in the process
  link_args: cc.get_supported_link_arguments('-Wl,--exclude-libs,ALL'),
  install: true)

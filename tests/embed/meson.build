# tests/embed/meson.build -- embedding tests: threads racing first use and tmk_isa_select (also the TSan stage's), no allocation/lock/print in evaluation calls.
embed_threads_dep = dependency('threads')
embed_env = {'TMK_ISA': ''}

# On the public API, with tests/'s harness and oracle (harness_dep: tmk.h's headers only, so each
# program here links the libtmk it tests).
embed_threads = executable('embed_threads', 'threads.c',
  dependencies: [tmk_dep, harness_dep, embed_threads_dep])
test('embed-threads', embed_threads, env: embed_env, suite: 'embed', timeout: 300)

# The interposers would fight the sanitizers' own malloc and locks: plain builds only. Static and
# shared, since a shared libtmk reaches malloc through the PLT and a static one directly.
if get_option('b_sanitize') == 'none'
  embed_dl = cc.find_library('dl', required: false)
  foreach kind : ['static', 'shared']
    exe = executable('embed_noalloc_' + kind, 'noalloc.c',
      dependencies: [kind == 'static' ? tmk_dep : tmk_shared_dep, harness_dep, m_dep, embed_threads_dep, embed_dl])
    test('embed-noalloc-' + kind, exe, env: embed_env, suite: 'embed', timeout: 120)
  endforeach
endif

# framework/core/: ground with no threads and no YAML: errors, time and durations,
# JSON writing (public rtf_json.h), and the internal helpers of rtf_core.h (strict
# numbers, file tests, output files, process spawning, policy names, the name registry,
# a library opened when first used: rtf_lazylib.h, which takes a mutex but starts no thread).
# Sees the public headers only; every other library may use it.
core_lib = static_library('rtf_core', files('time.c', 'error.c', 'json.c', 'num.c', 'os.c',
  'outfile.c', 'registry.c', 'helper.c', 'body.c', 'lazylib.c'),
  include_directories : ground_inc,
  dependencies : [dl_dep, thread_dep])
core_dep = declare_dependency(link_with : core_lib, include_directories : ground_inc,
  dependencies : [dl_dep, thread_dep])

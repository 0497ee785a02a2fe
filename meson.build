# rtframe: a real-time task framework (see README.md, ../shared/DESIGN.md for the design).
project('rtframe', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 0.63',
  default_options : ['c_std=gnu11', 'warning_level=3', 'buildtype=debugoptimized'])

cc = meson.get_compiler('c')
add_project_arguments('-D_GNU_SOURCE', '-Wno-unused-parameter', language : 'c')

m_dep = cc.find_library('m', required : true)
thread_dep = dependency('threads')
dl_dep = cc.find_library('dl', required : false)
cyaml_dep = dependency('libcyaml', required : true)
yaml_dep = dependency('yaml-0.1', required : true)

openmp_dep = dependency('openmp', required : get_option('openmp'))
if not openmp_dep.found()
  # without OpenMP the parallel loops run serially; their pragmas are then ignored on purpose
  add_project_arguments('-Wno-unknown-pragmas', language : 'c')
endif
lttng_ust_dep = dependency('lttng-ust', version : '>= 2.13', required : get_option('lttng'))
lttng_ctl_dep = dependency('lttng-ctl', required : get_option('lttng'))
bt2_dep = dependency('babeltrace2', required : get_option('lttng'))
have_lttng = lttng_ust_dep.found() and lttng_ctl_dep.found()
have_bt2 = bt2_dep.found()

conf = configuration_data()
conf.set_quoted('RTF_VERSION', meson.project_version())
conf.set10('RTF_HAVE_LTTNG', have_lttng)
conf.set10('RTF_HAVE_BABELTRACE2', have_bt2)
conf.set10('RTF_HAVE_OPENMP', openmp_dep.found())
configure_file(output : 'rtf_build.h', configuration : conf)
config_inc = include_directories('.')

gnuplot = find_program('gnuplot', required : false)

inc = include_directories('framework', 'schedulers', 'tasks', 'model', 'tcc')

# Dependency order: model <- tasks; framework core (time, errors) <- everything;
# tcc never links the runtime.
subdir('model')
subdir('framework')   # builds core_lib now; lists the runtime and CLI sources for below
subdir('tcc')
subdir('schedulers')
subdir('tasks')

# The runtime (threads, release loop, tracing) and the command line need all of the above.
# Static libraries carry only include paths; what links them (whole, so every
# registry entry is in) is the final executable or test.
runtime_lib = static_library('rtf_runtime', runtime_sources,
  include_directories : [inc, config_inc],
  dependencies : [thread_dep, m_dep, openmp_dep, runtime_extra_deps])
runtime_dep = declare_dependency(link_with : runtime_lib,
  include_directories : [inc, config_inc],
  dependencies : [core_dep, sched_dep, tasks_dep, tcc_dep, thread_dep, dl_dep, m_dep,
                  openmp_dep, runtime_extra_deps])

rtframe_exe = executable('rtframe', cli_sources,
  include_directories : [inc, config_inc],
  dependencies : [runtime_dep],
  export_dynamic : true,   # plugins loaded with --plugin resolve rtf_* symbols from here
  install : true)

install_headers(plugin_headers, subdir : 'rtframe')

subdir('tests')
subdir('bench')

pkg = import('pkgconfig')
pkg.generate(name : 'rtframe',
  description : 'rtframe plugin API (scheduler policies and task kinds)',
  subdirs : 'rtframe',
  requires : ['libcyaml'],   # rtf_task.h includes <cyaml/cyaml.h> (kinds' YAML schemas)
  install_dir : 'lib' / 'pkgconfig',
  version : meson.project_version())

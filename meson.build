# rtframe: a real-time task framework (see README.md, ../shared/DESIGN.md for the design).
project('rtframe', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 0.63',
  default_options : ['c_std=gnu11', 'warning_level=3', 'buildtype=debugoptimized'])

cc = meson.get_compiler('c')
add_project_arguments('-D_GNU_SOURCE', '-Wno-unused-parameter', language : 'c')
# Floating point is reproducible across architectures: no fused multiply-add unless the
# source asks for one. GCC contracts a*b+c into an FMA by default where the target has
# it (arm64, armhf with VFPv4), which changes the last bits of the quadrotor's
# trajectory; x86-64 without -mfma never fuses, so this changes nothing there.
add_project_arguments(cc.get_supported_arguments('-ffp-contract=off'), language : 'c')
# 32-bit hosts (armhf): 64-bit time_t and off_t, so times after 2038 and files over
# 2 GiB work, and time_t casts never truncate (glibc >= 2.34)
if cc.sizeof('void *') == 4
  add_project_arguments('-D_TIME_BITS=64', '-D_FILE_OFFSET_BITS=64', language : 'c')
endif

m_dep = cc.find_library('m', required : true)
thread_dep = dependency('threads')
dl_dep = cc.find_library('dl', required : false)
cyaml_dep = dependency('libcyaml', required : true)
yaml_dep = dependency('yaml-0.1', required : true)
# /proc/config.gz, for the preemption model a run reports (framework/runtime/environment.c);
# without zlib only /boot/config-RELEASE is read
zlib_dep = dependency('zlib', required : false)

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
# kernel scheduling events of every run (framework/runtime/ktrace.c) and their reading
# (tcc/why.c): optional like LTTng; without them runs fall back to schedstat counters
tracefs_dep = dependency('libtracefs', required : get_option('kernel_trace'))
traceevent_dep = dependency('libtraceevent', required : get_option('kernel_trace'))
tracecmd_dep = dependency('libtracecmd', required : get_option('kernel_trace'))
have_ktrace = tracefs_dep.found() and traceevent_dep.found() and tracecmd_dep.found()
ktrace_deps = have_ktrace ? [tracefs_dep, traceevent_dep, tracecmd_dep] : []
# Libraries rtframe does not link but loads when a command first calls them
# (framework/core/rtf_lazylib.h): liblttng-ctl (framework/runtime/lttng_ctl_lazy.c),
# libbabeltrace2 (tcc/bt2_lazy.c), libtracefs (framework/runtime/tracefs_lazy.c),
# libtraceevent and libtracecmd (tcc/tracecmd_lazy.c). Each is loaded by its soname,
# read from the library file the build would have linked (framework/core/
# elf_soname.py, which reads a cross build's target file too), else the soname of
# bookworm's packages (liblttng-ctl0, libbabeltrace2-0, libtracefs1, libtraceevent1,
# libtracecmd1).
lazy_libs = [
  ['RTF_LTTNG_CTL_SONAME', lttng_ctl_dep, 'liblttng-ctl', 'liblttng-ctl.so.0'],
  ['RTF_BABELTRACE2_SONAME', bt2_dep, 'libbabeltrace2', 'libbabeltrace2.so.0'],
  ['RTF_TRACEFS_SONAME', tracefs_dep, 'libtracefs', 'libtracefs.so.1'],
  ['RTF_TRACEEVENT_SONAME', traceevent_dep, 'libtraceevent', 'libtraceevent.so.1'],
  ['RTF_TRACECMD_SONAME', tracecmd_dep, 'libtracecmd', 'libtracecmd.so.1'],
]

conf = configuration_data()
conf.set_quoted('RTF_VERSION', meson.project_version())
conf.set10('RTF_HAVE_LTTNG', have_lttng)
python3 = find_program('python3')
foreach l : lazy_libs
  soname = l[3]
  if l[1].found()
    soname_run = run_command(python3, files('framework/core/elf_soname.py'),
      l[1].get_variable(pkgconfig : 'libdir', default_value : '/nonexistent') /
      (l[2] + '.so'), check : false)
    if soname_run.returncode() == 0
      soname = soname_run.stdout().strip()
      message(l[2] + ' is loaded when first used, as ' + soname + ' (its DT_SONAME)')
    else
      message(l[2] + '\'s soname not read from its file; loaded as ' + soname)
    endif
  endif
  conf.set_quoted(l[0], soname)
endforeach
conf.set10('RTF_HAVE_BABELTRACE2', have_bt2)
conf.set10('RTF_HAVE_KTRACE', have_ktrace)
conf.set10('RTF_HAVE_OPENMP', openmp_dep.found())
conf.set10('RTF_HAVE_ZLIB', zlib_dep.found())
# Helper programs run by absolute path found here, never looked up in PATH at run time
# (README, "Security"); '' when not found (then only RTF_GNUPLOT / RTF_LTTNG_SESSIOND).
gnuplot = find_program('gnuplot', required : false)
sessiond = find_program('lttng-sessiond', required : false)
conf.set_quoted('RTF_GNUPLOT_PATH', gnuplot.found() ? gnuplot.full_path() : '')
conf.set_quoted('RTF_LTTNG_SESSIOND_PATH', sessiond.found() ? sessiond.full_path() : '')
configure_file(output : 'rtf_build.h', configuration : conf)
config_inc = include_directories('.')

# Include directories, one per room. Each library below is given only the rooms it
# may use, so an include the wrong way fails to compile (CONTRIBUTING.md, "Rooms"):
#   core <- model <- tcc <- schedulers <- tasks <- config <- runtime <- cli
# model/ sees nothing of ours; tcc/ the public API and core; schedulers/ those and
# tcc/; tasks/ the public API, core and model/; config, runtime and cli all before them.
pub_inc = include_directories('framework/include/rtframe')
core_inc = include_directories('framework/core')
model_inc = include_directories('model')
tcc_inc = include_directories('tcc')
sched_inc = include_directories('schedulers', 'schedulers/analysis', 'schedulers/sim')
tasks_inc = include_directories('tasks')
cfg_inc = include_directories('framework/config')
runtime_inc = include_directories('framework/runtime')
cli_inc = include_directories('framework/cli')
ground_inc = [pub_inc, core_inc, config_inc]   # config_inc: the generated rtf_build.h
# every room, for what sits above them all (cli, tests, bench)
inc = ground_inc + [model_inc, tcc_inc, sched_inc, tasks_inc, cfg_inc, runtime_inc, cli_inc]

plugin_headers = []
subdir('framework/include/rtframe')
subdir('framework/core')
subdir('model')
subdir('tcc')
subdir('schedulers')
subdir('tasks')
subdir('framework/config')
subdir('framework/runtime')
subdir('framework/cli')
rtframe_exe = executable('rtframe', cli_sources,
  include_directories : inc,
  dependencies : [runtime_dep],
  export_dynamic : true,   # plugins loaded with --plugin resolve rtf_* symbols from here
  install : true)

# a man page per subcommand, generated from its --help text by the built program
# (framework/cli/help2man.py fails the build when a command prints no help)
rtf_commands = ['check', 'run', 'simulate', 'plant', 'tcc', 'export', 'compare', 'sweep',
  'taskgen', 'experiment', 'report', 'why', 'recover']
man_pages = ['rtframe.1']
foreach c : rtf_commands
  man_pages += 'rtframe-' + c + '.1'
endforeach
custom_target('man', output : man_pages,
  command : [python3, files('framework/cli/help2man.py'), rtframe_exe, '@OUTDIR@'] + rtf_commands,
  build_by_default : true, install : true, install_dir : get_option('mandir') / 'man1')

install_headers(plugin_headers, subdir : 'rtframe')

subdir('tests')
# `meson test -C build` leaves out the long runs; `--suite slow` runs them
add_test_setup('default', exclude_suites : ['slow'], is_default : true)
subdir('bench')

pkg = import('pkgconfig')
pkg.generate(name : 'rtframe',
  description : 'rtframe plugin API (scheduler policies and task kinds)',
  subdirs : 'rtframe',
  requires : ['libcyaml'],   # rtf_task.h includes <cyaml/cyaml.h> (kinds' YAML schemas)
  install_dir : 'lib' / 'pkgconfig',
  version : meson.project_version())

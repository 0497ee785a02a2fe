# framework/runtime/: runs (threads, periodic release, run directories, summary,
# channels, plugin loading), tracing, one simulation as a run directory, and the
# multi-run steps of compare and sweep (multirun.c).
runtime_room_inc = ground_inc + [model_inc, tcc_inc, sched_inc, tasks_inc, cfg_inc, runtime_inc]

# tracing: trace_none.c without LTTng, session control and the event calls with it;
# its own library so the trace probe and benchmark link it without the runtime.
# The LTTng-UST provider (trace_tp.c) is a module of its own, the only thing linked
# with liblttng-ust, loaded by trace_lttng.c when a traced run starts (rtf_tp_ops.h):
# built beside the program for runs from the build tree, installed into
# LIBDIR/rtframe for installed runs; rtf_tp_build.h holds both paths.
if have_lttng
  tp_module_name = 'rtframe-lttng-ust'
  tp_module = shared_module(tp_module_name, files('trace_tp.c'),
    name_prefix : '', name_suffix : 'so',
    include_directories : [runtime_inc],
    dependencies : [lttng_ust_dep, dl_dep],
    gnu_symbol_visibility : 'hidden',
    install : true,
    install_dir : get_option('libdir') / 'rtframe')
  tp_conf = configuration_data()
  tp_conf.set_quoted('RTF_TP_MODULE_BUILT', tp_module.full_path())
  tp_conf.set_quoted('RTF_TP_BUILD_ROOT', meson.project_build_root())
  tp_conf.set_quoted('RTF_TP_MODULE_INSTALLED', get_option('prefix') / get_option('libdir') /
                     'rtframe' / (tp_module_name + '.so'))
  configure_file(output : 'rtf_tp_build.h', configuration : tp_conf)
  # liblttng-ctl's headers only: its functions are trampolines that load it when
  # first called (lttng_ctl_lazy.c), so rtframe has no DT_NEEDED on it
  trace_sources = files('trace_lttng.c', 'lttng_ctl_lazy.c')
  trace_extra_deps = [lttng_ctl_dep.partial_dependency(compile_args : true, includes : true),
                      dl_dep]
  tp_module_targets = [tp_module]   # for the tests' depends
else
  tp_module_targets = []
  trace_sources = files('trace_none.c')
  trace_extra_deps = []
endif
# the kernel trace (ktrace.c) too: the benchmark measures its markers. libtracefs's
# headers only: its functions are trampolines that load it when first called
# (tracefs_lazy.c), so rtframe has no DT_NEEDED on it
trace_sources += files('ktrace.c', 'stale.c')
if have_ktrace
  trace_sources += files('tracefs_lazy.c')
  trace_extra_deps += [tracefs_dep.partial_dependency(compile_args : true, includes : true)]
endif
trace_lib = static_library('rtf_trace', trace_sources,
  include_directories : runtime_room_inc,
  dependencies : [cyaml_dep, thread_dep, trace_extra_deps])
trace_dep = declare_dependency(link_with : trace_lib, include_directories : [runtime_inc],
  dependencies : [core_dep, tcc_dep, cyaml_dep, thread_dep, trace_extra_deps])

runtime_sources = files('origin.c', 'plugin.c', 'prefault.c', 'run.c', 'run_thread.c', 'rundir.c',
  'summary.c', 'chan_registry.c', 'simrun.c', 'multirun.c', 'locks.c', 'environment.c',
  'summary_chains.c', 'summary_control.c', 'cpuset.c', 'stream.c', 'recover.c', 'limits.c')
runtime_lib = static_library('rtf_runtime', runtime_sources,
  include_directories : runtime_room_inc,
  dependencies : [thread_dep, m_dep, openmp_dep, cyaml_dep, yaml_dep, trace_extra_deps,
                  zlib_dep])
runtime_dep = declare_dependency(link_with : runtime_lib,
  include_directories : [runtime_inc],
  dependencies : [config_dep, trace_dep, core_dep, sched_dep, tasks_dep, tcc_dep,
                  thread_dep, dl_dep, m_dep, openmp_dep, zlib_dep])

# the Trace Compass data-driven analysis of the rtframe events (README, "Trace events")
install_data('tracecompass/rtframe-jobs.xml', install_dir : get_option('datadir') / 'rtframe')

# framework/: the runtime and the command line.
#
# core_lib (time, errors) has no threads and no I/O beyond formatting; every other
# library may use it. The runtime and CLI sources are only listed here; the top-level
# meson.build builds them once schedulers, tasks and tcc exist.
core_lib = static_library('rtf_core', files('time.c', 'error.c'),
  include_directories : [inc, config_inc])
core_dep = declare_dependency(link_with : core_lib, include_directories : [inc, config_inc])

# YAML task sets (libcyaml), --set overrides
config_sources = files('config.c', 'config_doc.c', 'config_schema.c', 'config_override.c')
# threads, periodic release, run directory, summary, plugins
run_sources = files('plugin.c', 'run.c', 'run_thread.c', 'rundir.c', 'summary.c',
  'chan_registry.c')
# tracing: trace_none.c without LTTng, the LTTng-UST provider and session control with it
if have_lttng
  trace_sources = files('trace_lttng.c', 'trace_tp.c')
else
  trace_sources = files('trace_none.c')
endif
runtime_extra_deps = [cyaml_dep, yaml_dep]
if have_lttng
  runtime_extra_deps += [lttng_ust_dep, lttng_ctl_dep]
endif

runtime_sources = config_sources + run_sources + trace_sources

# the rtframe executable: main.c dispatches to one cmd_*.c per subcommand
cli_sources = files('main.c', 'cli.c', 'cmd_check.c', 'cmd_plant.c', 'cmd_tcc.c', 'cmd_export.c', 'cmd_run.c',
  'cmd_compare.c', 'cmd_sweep.c')
# simulator, taskgen, experiments (area: sim)
cli_sources += files('cmd_simulate.c', 'cmd_taskgen.c', 'cmd_experiment.c')
# one simulation as a run directory: simulate and compare --simulate (area: polish)
cli_sources += files('simrun.c')

plugin_headers = files('rtf_time.h', 'rtf_error.h', 'rtf_taskset.h', 'rtf_plugin.h')

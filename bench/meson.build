# bench/: benchmark programs (never run by `meson test`); bench/run.sh drives them.

# --- simulator and analysis throughput (area: sim); bench/run.sh runs them.
bench_sim_deps = [sched_dep, core_dep, tcc_dep, m_dep, thread_dep, openmp_dep]
bench_sim_exe = executable('bench_sim', 'bench_sim.c',
  include_directories : inc, dependencies : bench_sim_deps)
bench_analysis_exe = executable('bench_analysis', 'bench_analysis.c',
  include_directories : inc, dependencies : bench_sim_deps)

# --- tracing cost and trace reading (area: trace); bench/run.sh runs
# `bench_trace [--quick] --rtframe RTFRAME --config configs/mixed-rm.yaml`
# (with the kernel trace's costs too: --only kernel, --only kernel-run).
if have_lttng and have_bt2
  bench_trace_exe = executable('bench_trace', 'bench_trace.c',
    include_directories : inc,
    dependencies : [trace_dep, tasks_dep])
endif

# --- benchmarks against peers (area: bench): the plant bench, and the one command
# bench/run.sh as `ninja -C BUILD bench` (full run, results into bench/results/) and
# `ninja -C BUILD bench-quick` (the CI smoke run, results under BUILD/bench-quick/).
bench_plant_exe = executable('bench_plant', 'bench_plant.c',
  include_directories : inc, dependencies : [runtime_dep])
# the smallest periodic real-time loop, step 1's second peer for release latency
bench_release_loop_exe = executable('bench_release_loop', 'bench_release_loop.c',
  dependencies : [thread_dep])
bench_depends = [rtframe_exe, bench_plant_exe, bench_sim_exe, bench_analysis_exe,
  bench_release_loop_exe] + tp_module_targets
if is_variable('bench_trace_exe')
  bench_depends += [bench_trace_exe]
endif
run_target('bench', command : [files('run.sh'), '--build', meson.project_build_root()],
  depends : bench_depends)
run_target('bench-quick', command : [files('run.sh'), '--quick', '--build',
  meson.project_build_root(), '--out', meson.project_build_root() / 'bench-quick'],
  depends : bench_depends)

# tests/: one meson test() per suite binary. Suites (CONTRIBUTING.md, "Test suites"):
# model, config, tcc, run, sched, sim, trace, polish, golden, fuzz-replay run by
# default; 'slow' (long runs) and 'fuzz' (bounded fuzzing, -Dfuzz=true) on request.
test_env = environment()
test_env.set('RTFRAME', rtframe_exe.full_path())
test_env.set('RTF_SOURCE_ROOT', meson.project_source_root())
test_env.set('RTF_BUILD_ROOT', meson.project_build_root())
# a cross build's tests compile plugins (test_sched) with the target's compiler, so the
# .so they load under emulation is of the target's architecture
if meson.is_cross_build()
  test_env.set('CC', ' '.join(cc.cmd_array()))
endif

test_common = static_library('rtf_testlib', files('rtf_test.c'),
  include_directories : inc)
test_dep = declare_dependency(link_with : test_common, include_directories : include_directories('.'))

# --- fuzzing (area: fuzz/sanitizers): regression replay in every build; the libFuzzer
# harnesses themselves only with -Dfuzz=true (tests/fuzz/meson.build checks the option).
subdir('fuzz')

# --- model and quadrotor kind (area: model): the model and task-kind libraries.
test_model_exe = executable('test_model', 'test_model.c',
  include_directories : inc,
  dependencies : [model_dep, tasks_dep, core_dep, cyaml_dep, openmp_dep, m_dep, test_dep])
test('model', test_model_exe, env : test_env, timeout : 60, suite : 'model')
# control quality: by hand (model), the schedules through the loader, real flights (slow)
test_control_exe = executable('test_control', 'test_control.c',
  include_directories : inc,
  dependencies : [tasks_dep, core_dep, m_dep, test_dep])
test('control', test_control_exe, env : test_env, timeout : 60, suite : 'model',
  depends : rtframe_exe)
test('control-flights', test_control_exe, args : ['closed_loop_holds_unloaded_and_degrades_overloaded'],
  env : test_env, timeout : 300, suite : 'slow', is_parallel : false, depends : rtframe_exe)
test_plant_exe = executable('test_plant', 'test_plant.c', dependencies : [test_dep, m_dep])
test('plant', test_plant_exe, env : test_env, timeout : 60, suite : 'model',
  depends : rtframe_exe)

# --- tracing (area: trace): LTTng-UST tracing, session control and the babeltrace2
# reader. trace_probe drives rtf_trace.h directly (it links the trace library, not the
# runtime); test_trace runs it, rtframe run and export.
if have_lttng and have_bt2
  trace_probe_exe = executable('trace_probe', 'trace_probe.c',
    include_directories : inc,
    dependencies : [trace_dep, tasks_dep])
  # a shared object whose constructor writes $RTF_MARKER: planted as a babeltrace2
  # plugin by the environment, it must never be loaded (README, "Security")
  marker_so = shared_module('rtf-marker', 'envplugin/marker.c', name_prefix : '')
  test_env.set('RTF_MARKER_SO', marker_so.full_path())
  test_trace_exe = executable('test_trace', 'test_trace.c',
    include_directories : inc,
    dependencies : [core_dep, tcc_dep, lttng_ctl_dep, test_dep])
  test('trace', test_trace_exe, env : test_env, timeout : 240, suite : 'trace',
    is_parallel : false, depends : [trace_probe_exe, rtframe_exe, marker_so] + tp_module_targets)
  # liblttng-ctl and libbabeltrace2 are loaded on first use only (lttng_ctl_lazy.c,
  # tcc/bt2_lazy.c); one case is an untraced run, so not in parallel with the
  # real-time suites
  test_lazylib_exe = executable('test_lazylib', 'test_lazylib.c',
    include_directories : inc,
    dependencies : [trace_dep, tasks_dep, test_dep])
  test('lazylib', test_lazylib_exe, env : test_env, timeout : 120, suite : 'trace',
    is_parallel : false, depends : [rtframe_exe] + tp_module_targets)
  # a burst of 3 million events into a channel sized too small (~10 s, 240 MB)
  test('trace-losses', test_trace_exe, args : ['own_session_losses_are_detected'],
    env : test_env, timeout : 300, suite : 'slow', is_parallel : false,
    depends : [trace_probe_exe, rtframe_exe] + tp_module_targets)
endif

# --- TCC analysis (area: tcc): instance records, the TCC math and Table 2 fitter, and
# `rtframe tcc` through the CLI. Links only core + tcc, never the runtime.
test_record_exe = executable('test_record', 'test_record.c',
  include_directories : inc,
  dependencies : [core_dep, tcc_dep, m_dep, test_dep])
test('record', test_record_exe, env : test_env, timeout : 30, suite : 'tcc')
test_tcc_exe = executable('test_tcc', 'test_tcc.c',
  include_directories : inc,
  dependencies : [core_dep, tcc_dep, m_dep, test_dep])
test('tcc', test_tcc_exe, env : test_env, timeout : 60, suite : 'tcc',
  depends : [rtframe_exe])
test_pwcet_exe = executable('test_pwcet', 'test_pwcet.c',
  include_directories : inc,
  dependencies : [core_dep, tcc_dep, m_dep, test_dep])
test('pwcet', test_pwcet_exe, env : test_env, timeout : 120, suite : 'tcc',
  depends : [rtframe_exe])

# --- runtime (area: run): the run-directory writer and `rtframe run` itself (in-process runs with test-only kinds, and the CLI). Runs
# real SCHED_FIFO / SCHED_DEADLINE threads as root, so not in parallel with others.
test_rundir_exe = executable('test_rundir', 'test_rundir.c',
  include_directories : inc,
  dependencies : [runtime_dep, test_dep])
test('rundir', test_rundir_exe, env : test_env, timeout : 30, suite : 'run')
# cause-effect chains: config, hand-computed simulation, bounds, a real run and export
test_chains_exe = executable('test_chains', 'test_chains.c',
  include_directories : inc,
  dependencies : [runtime_dep, test_dep])
test('chains', test_chains_exe, env : test_env, timeout : 120, suite : 'run',
  is_parallel : false, depends : [rtframe_exe])

test_run_exe = executable('test_run', 'test_run.c',
  include_directories : inc,
  dependencies : [runtime_dep, test_dep])
test('run', test_run_exe, env : test_env, timeout : 180, suite : 'run',
  is_parallel : false, depends : rtframe_exe)

# shared resources, task bodies, sporadic arrivals (issue 13): config errors, blocking
# terms by hand, the kernel's view of a held ceiling, real runs under ceiling
test_locks_exe = executable('test_locks', 'test_locks.c',
  include_directories : inc,
  dependencies : [runtime_dep, test_dep])
test('locks', test_locks_exe, env : test_env, timeout : 120, suite : 'run',
  is_parallel : false)

# --- YAML task sets (area: config): durations, the loader through its C API (with
# test-only kinds and scheduler registered in the binary), and `rtframe check`.
test_time_exe = executable('test_time', 'test_time.c',
  include_directories : inc,
  dependencies : [core_dep, test_dep])
test('time', test_time_exe, env : test_env, timeout : 30, suite : 'config')
test_config_exe = executable('test_config', 'test_config.c',
  include_directories : inc,
  dependencies : [runtime_dep, test_dep])
test('config', test_config_exe, env : test_env, timeout : 60, suite : 'config',
  depends : [rtframe_exe])

# --- scheduler plugins, load and controller kinds, .so plugins (area: sched). The
# test links the runtime (plugin loader) and exports its symbols, so plugins
# built from tests/plugin against a `meson install --destdir` tree resolve rtf_*.
# Not parallel: it saturates SCHED_DEADLINE bandwidth on purpose (EBUSY case).
test_sched_exe = executable('test_sched', 'test_sched.c',
  include_directories : inc,
  dependencies : [runtime_dep, test_dep],
  export_dynamic : true)
test('sched', test_sched_exe, env : test_env, timeout : 120, suite : 'sched',
  is_parallel : false, depends : [rtframe_exe])

# --- schedulability analysis, simulator, taskgen, experiments (area: sim)
sim_test_deps = [sched_dep, core_dep, tcc_dep, m_dep, thread_dep, openmp_dep, test_dep]
test_analysis_exe = executable('test_analysis', 'test_analysis.c',
  include_directories : inc, dependencies : sim_test_deps)
test('analysis', test_analysis_exe, env : test_env, timeout : 60, suite : 'sim',
  depends : [rtframe_exe])
test_global_exe = executable('test_global', 'test_global.c',
  include_directories : inc, dependencies : sim_test_deps)
test('global', test_global_exe, env : test_env, timeout : 60, suite : 'sim')
test_sim_mp_exe = executable('test_sim_mp', 'test_sim_mp.c',
  include_directories : inc, dependencies : sim_test_deps)
test('sim-mp', test_sim_mp_exe, env : test_env, timeout : 60, suite : 'sim',
  depends : [rtframe_exe])
test_sim_exe = executable('test_sim', 'test_sim.c',
  include_directories : inc, dependencies : sim_test_deps)
test('sim', test_sim_exe, env : test_env, timeout : 120, suite : 'sim',
  depends : [rtframe_exe])
test_taskgen_exe = executable('test_taskgen', 'test_taskgen.c',
  include_directories : inc, dependencies : sim_test_deps)
test('taskgen', test_taskgen_exe, env : test_env, timeout : 60, suite : 'sim',
  depends : [rtframe_exe])
# `rtframe compare` and `rtframe sweep` on short real runs (area: tcc); not in parallel
# with other suites, so the sweep's timing is not disturbed by them.
test_compare_exe = executable('test_compare', 'test_compare.c',
  include_directories : inc,
  dependencies : [core_dep, tcc_dep, test_dep])
test('compare', test_compare_exe, env : test_env, timeout : 180, suite : 'tcc',
  is_parallel : false, depends : [rtframe_exe])

# --- kernel trace and `rtframe why` (area: ktrace): a recorded run attributed offline,
# and real runs with their kernel trace (root, tracefs). Not in parallel: the live
# cases measure interference and must not be disturbed by other suites.
if have_ktrace
  test_why_exe = executable('test_why', 'test_why.c',
    include_directories : inc,
    dependencies : [core_dep, tcc_dep, test_dep])
  test('why', test_why_exe, env : test_env, timeout : 240, suite : 'why',
    is_parallel : false, depends : [rtframe_exe])
endif

# --- polish (area: polish): the console summary's real-time line for simulations
test_polish_exe = executable('test_polish', 'test_polish.c',
  include_directories : inc,
  dependencies : [runtime_dep, test_dep])
test('polish', test_polish_exe, env : test_env, timeout : 60, suite : 'polish',
  depends : [rtframe_exe])

# --- golden outputs (area: layout): help pages, plant, simulate, check (--json), tcc,
# compare --simulate, taskgen and experiment on fixed inputs and seeds, byte for byte
# against tests/golden/expected/ (offline; regenerate on purpose with golden.sh --update)
test('golden', find_program('golden/golden.sh'),
  args : [rtframe_exe, meson.project_source_root(), meson.project_build_root() / 'golden-work'],
  timeout : 120, suite : 'golden')

# --- report (area: report): `rtframe report` pages opened in headless Chromium;
# skipped (77) when chromium is not installed
test('report', find_program('python3'), args : [files('test_report.py')], env : test_env,
  timeout : 300, suite : 'report', depends : [rtframe_exe])
# the shipped Trace Compass analysis against rtf_tp.h (and Trace Compass's XSD when
# RTF_TRACECOMPASS_XSD names it)
test('tracecompass', find_program('python3'), args : [files('test_tracecompass.py')],
  env : test_env, timeout : 30, suite : 'report')
# bash completion against the built program's help texts
test('completion', find_program('python3'), args : [files('test_completion.py')],
  env : test_env, timeout : 60, suite : 'report', depends : [rtframe_exe])

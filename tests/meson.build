# tests/: one meson test() per suite. Suites: default (unit + integration, fast),
# 'slow' (long runs), 'fuzz' (bounded fuzzing, -Dfuzz=true).
test_env = environment()
test_env.set('RTFRAME', rtframe_exe.full_path())
test_env.set('RTF_SOURCE_ROOT', meson.project_source_root())
test_env.set('RTF_BUILD_ROOT', meson.project_build_root())

test_common = static_library('rtf_testlib', files('rtf_test.c'),
  include_directories : [inc, config_inc])
test_dep = declare_dependency(link_with : test_common, include_directories : include_directories('.'))

# --- fuzzing (area: fuzz/sanitizers): regression replay in every build; the libFuzzer
# harnesses themselves only with -Dfuzz=true (tests/fuzz/meson.build checks the option).
subdir('fuzz')

# --- TCC analysis (area: tcc): instance records, the TCC math and Table 2 fitter, and
# `rtframe tcc` through the CLI. Links only core + tcc, never the runtime.
test_record_exe = executable('test_record', 'test_record.c',
  include_directories : [inc, config_inc],
  dependencies : [core_dep, tcc_dep, m_dep, test_dep])
test('record', test_record_exe, env : test_env, timeout : 30, suite : 'tcc')
test_tcc_exe = executable('test_tcc', 'test_tcc.c',
  include_directories : [inc, config_inc],
  dependencies : [core_dep, tcc_dep, m_dep, test_dep])
test('tcc', test_tcc_exe, env : test_env, timeout : 60, suite : 'tcc',
  depends : [rtframe_exe])

# --- model and quadrotor kind (area: model): the model library plus tasks/quadrotor.c
# compiled in directly, so this suite does not depend on other kinds being complete.
test_model_exe = executable('test_model', 'test_model.c', '../tasks/quadrotor.c',
  include_directories : [inc, config_inc],
  dependencies : [model_dep, core_dep, cyaml_dep, openmp_dep, m_dep, test_dep])
test('model', test_model_exe, env : test_env, timeout : 60, suite : 'model')
test_plant_exe = executable('test_plant', 'test_plant.c', dependencies : [test_dep, m_dep])
test('plant', test_plant_exe, env : test_env, timeout : 60, suite : 'model',
  depends : rtframe_exe)

# --- YAML task sets (area: config): durations, the loader through its C API (with
# test-only kinds and scheduler registered in the binary), and `rtframe check`.
test_time_exe = executable('test_time', 'test_time.c',
  include_directories : [inc, config_inc],
  dependencies : [core_dep, test_dep])
test('time', test_time_exe, env : test_env, timeout : 30, suite : 'config')
test_config_exe = executable('test_config', 'test_config.c',
  include_directories : [inc, config_inc],
  dependencies : [runtime_dep, test_dep])
test('config', test_config_exe, env : test_env, timeout : 60, suite : 'config',
  depends : [rtframe_exe])

# tests/: one meson test() per suite. Suites: default (unit + integration, fast),
# 'slow' (long runs), 'fuzz' (bounded fuzzing, -Dfuzz=true).
test_env = environment()
test_env.set('RTFRAME', rtframe_exe.full_path())
test_env.set('RTF_SOURCE_ROOT', meson.project_source_root())
test_env.set('RTF_BUILD_ROOT', meson.project_build_root())

test_common = static_library('rtf_testlib', files('rtf_test.c'),
  include_directories : [inc, config_inc])
test_dep = declare_dependency(link_with : test_common, include_directories : include_directories('.'))

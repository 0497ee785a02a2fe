# tests/fuzz/: libFuzzer harnesses and their replay tests (area: fuzzing; see
# tests/fuzz/README.md).
#
# Every build: replay_NAME feeds the seed corpus and every regression input to the
# harness (suite 'fuzz-replay'), so a crash found once stays fixed.
# -Dfuzz=true with clang: fuzz_NAME is a libFuzzer binary and
# `meson test --suite fuzz` fuzzes each for 20 s on a COPY of its seed corpus in the
# build directory (the source tree is never written). For coverage feedback from
# the libraries, not just the harness, they must be instrumented too: configure as
# tests/fuzz/run-fuzz.sh does (-Dc_args=-fsanitize=fuzzer-no-link
# -Db_sanitize=address,undefined -Db_lundef=false).

fuzz_util = files('fuzz_util.c')
fuzz_src_dir = meson.current_source_dir()

# name : [harness source, dependencies]
fuzz_targets = {
  'duration' : [files('fuzz_duration.c'), [core_dep]],
  'csv' : [files('fuzz_csv.c', 'fuzz_records.c'), [tcc_dep]],
}
# The direct CTF reader is built with the trace reader (libbabeltrace2's headers).
if have_bt2
  fuzz_targets += { 'ctf' : [files('fuzz_ctf.c', 'fuzz_records.c'), [tcc_dep]] }
endif
# The YAML loader's harnesses need the loader (framework/config*.c) to exist.
if config_sources.length() > 0
  fuzz_targets += {
    'config' : [files('fuzz_config.c', 'fuzz_taskset.c'), [runtime_dep]],
    'override' : [files('fuzz_override.c', 'fuzz_taskset.c'), [runtime_dep]],
  }
endif

# replays inherit the caller's sanitizer options (tests/sanitize.sh sets log_path);
# libFuzzer needs UBSan to halt, or undefined behaviour would not count as a crash
replay_env = environment()
replay_env.set('RTF_SOURCE_ROOT', meson.project_source_root())
fuzz_env = environment()
fuzz_env.set('RTF_SOURCE_ROOT', meson.project_source_root())
fuzz_env.set('ASAN_OPTIONS', 'detect_leaks=1:abort_on_error=1')
fuzz_env.set('UBSAN_OPTIONS', 'halt_on_error=1:print_stacktrace=1')

foreach name, t : fuzz_targets
  replay = executable('replay_' + name, [t[0], fuzz_util, files('replay.c')],
    dependencies : t[1],
    include_directories : inc,
    build_by_default : true)
  test('fuzz-replay-' + name, replay,
    args : [fuzz_src_dir / 'regressions' / name, fuzz_src_dir / 'corpus' / name],
    env : replay_env, suite : 'fuzz-replay', timeout : 120)
endforeach

if get_option('fuzz')
  if cc.get_id() != 'clang'
    error('-Dfuzz=true needs clang (libFuzzer): CC=clang meson setup ...')
  endif
  if not get_option('c_args').contains('-fsanitize=fuzzer-no-link')
    warning('fuzz: the libraries are not instrumented for coverage; configure with ' +
            '-Dc_args=-fsanitize=fuzzer-no-link (tests/fuzz/run-fuzz.sh does)')
  endif
  if get_option('b_sanitize') == 'none'
    warning('fuzz: configure with -Db_sanitize=address,undefined to catch memory errors')
  endif
  cp = find_program('cp')
  foreach name, t : fuzz_targets
    harness = executable('fuzz_' + name, [t[0], fuzz_util],
      dependencies : t[1],
      include_directories : inc,
      c_args : ['-fsanitize=fuzzer'],
      link_args : ['-fsanitize=fuzzer'])
    # libFuzzer adds the inputs it finds to the first directory: a copy, never the source
    corpus_copy = custom_target('fuzz-corpus-' + name,
      output : 'corpus-' + name,
      command : [cp, '-rT', fuzz_src_dir / 'corpus' / name, '@OUTPUT@'],
      build_always_stale : true, build_by_default : true)
    fuzz_args = ['-max_total_time=20', '-rss_limit_mb=2048', '-timeout=10',
                 '-print_final_stats=1',
                 '-artifact_prefix=' + meson.current_build_dir() / name + '-']
    if import('fs').is_file(fuzz_src_dir / name + '.dict')
      fuzz_args += '-dict=' + (fuzz_src_dir / name + '.dict')
    endif
    test('fuzz-' + name, harness,
      args : fuzz_args + [corpus_copy.full_path(), fuzz_src_dir / 'regressions' / name],
      depends : corpus_copy, env : fuzz_env, workdir : meson.current_build_dir(),
      suite : 'fuzz', timeout : 120)
  endforeach
endif

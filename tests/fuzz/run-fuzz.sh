#!/usr/bin/env bash
# run-fuzz.sh - configure the libFuzzer build, fuzz the harnesses, and summarize.
#
# Usage: tests/fuzz/run-fuzz.sh [--build-dir DIR] [--time SECONDS] [--keep-going]
#                               [--jobs N] [TARGET...]
#        tests/fuzz/run-fuzz.sh --suite [--build-dir DIR]
#   --build-dir DIR  fuzz build directory (default: build-fuzz under the source root);
#                    configured when missing with clang, -Dfuzz=true, ASan + UBSan and
#                    -fsanitize=fuzzer-no-link on every library (coverage feedback)
#   --time SECONDS   fuzzing time per target (default 60)
#   --keep-going     libFuzzer fork mode (-fork=N -ignore_crashes=1): go on after a
#                    crash and collect every crashing input, for long campaigns
#   --jobs N         fork-mode workers (default 1; implies --keep-going)
#   TARGET           duration, csv, ctf, config, override (default: every harness built)
#   --suite          what CI runs: configure DIR if needed, then
#                    `meson test -C DIR --suite fuzz` (20 s per harness, see
#                    tests/fuzz/meson.build), closing with "N passed, N failed"
#
# Inputs libFuzzer finds accumulate in DIR/tests/fuzz/corpus-TARGET (a copy of
# tests/fuzz/corpus/TARGET; the source tree is never written); the regression inputs
# tests/fuzz/regressions/TARGET are replayed first. Crashing inputs are written to
# DIR/tests/fuzz/TARGET-crash-* (and leak-*, timeout-*, oom-*); to keep one, minimize
# it (fuzz_TARGET -minimize_crash=1 -runs=100000 FILE) and copy it to
# tests/fuzz/regressions/TARGET/. Per target the script prints executions, corpus
# size and crashing inputs, then "N passed, N failed"; exit status 1 when any
# target crashed, 2 on usage errors.
set -euo pipefail

src=$(cd "$(dirname "$0")/../.." && pwd)
build="$src/build-fuzz"
time=60
fork=0
jobs=1
suite=0
targets=()
while [ $# -gt 0 ]; do
	case "$1" in
	--build-dir) build=$(realpath -m "$2"); shift ;;
	--time) time=$2; shift ;;
	--keep-going) fork=1 ;;
	--jobs) jobs=$2; fork=1; shift ;;
	--suite) suite=1 ;;
	-h|--help) sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
	-*) echo "run-fuzz.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
	*) targets+=("$1") ;;
	esac
	shift
done
case "$time" in ''|*[!0-9]*) echo "run-fuzz.sh: --time needs whole seconds" >&2; exit 2 ;; esac

if [ ! -f "$build/build.ninja" ]; then
	CC=clang meson setup "$build" "$src" -Dfuzz=true \
		-Db_sanitize=address,undefined -Db_lundef=false \
		-Dc_args=-fsanitize=fuzzer-no-link -Dc_link_args=-fsanitize=fuzzer-no-link
fi
fz="$build/tests/fuzz"
if [ "$suite" -eq 1 ]; then
	rc=0
	json="$build/meson-logs/testlog.json"
	rm -f "$json"
	meson test -C "$build" --suite fuzz --print-errorlogs || rc=$?
	ok=0
	bad=0
	if [ -f "$json" ]; then
		ok=$(grep -c '"result": "OK"' "$json" || true)
		bad=$(grep -c -E '"result": "(FAIL|TIMEOUT|ERROR)"' "$json" || true)
	fi
	[ "$rc" -ne 0 ] && [ "${bad:-0}" -eq 0 ] && bad=1
	echo "${ok:-0} passed, ${bad:-0} failed"
	exit $((bad > 0 ? 1 : 0))
fi
if [ ${#targets[@]} -eq 0 ]; then
	for t in duration csv ctf config override; do
		# only harnesses this build defines (config/override need the YAML loader)
		ninja -C "$build" -t targets all 2>/dev/null | grep -q "^tests/fuzz/fuzz_$t:" &&
			targets+=("$t")
	done
fi
[ ${#targets[@]} -gt 0 ] || { echo "run-fuzz.sh: no fuzz harness in $build" >&2; exit 2; }
ninja_targets=()
for t in "${targets[@]}"; do
	ninja_targets+=("tests/fuzz/fuzz_$t" "tests/fuzz/corpus-$t")
done
ninja -C "$build" "${ninja_targets[@]}"

export RTF_SOURCE_ROOT="$src" # fuzz_ctf's fixed metadata (tests/fuzz/ctf-metadata)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
passed=0
failed=0
for t in "${targets[@]}"; do
	log="$fz/run-fuzz-$t.log"
	args=(-max_total_time="$time" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
		-artifact_prefix="$fz/$t-")
	[ -f "$src/tests/fuzz/$t.dict" ] && args+=(-dict="$src/tests/fuzz/$t.dict")
	[ "$fork" -eq 1 ] && args+=(-fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
	before=$(find "$fz" -maxdepth 1 -name "$t-*" -newer "$fz/fuzz_$t" 2>/dev/null | wc -l)
	start=$(date +%s)
	echo "run-fuzz.sh: fuzzing $t for ${time}s (log: $log)"
	rc=0
	(cd "$fz" && "./fuzz_$t" "${args[@]}" "corpus-$t" "$src/tests/fuzz/regressions/$t") \
		>"$log" 2>&1 || rc=$?
	end=$(date +%s)
	# executions: the final stats line, or in fork mode the last status line
	execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
	[ -n "$execs" ] || execs=$(sed -n 's/^#\([0-9][0-9]*\)[: ].*/\1/p' "$log" | tail -1)
	corpus=$(find "$fz/corpus-$t" -type f | wc -l)
	crashes=$(find "$fz" -maxdepth 1 \( -name "$t-crash-*" -o -name "$t-leak-*" \
		-o -name "$t-timeout-*" -o -name "$t-oom-*" \) -newer "$fz/fuzz_$t" | wc -l)
	new=$((crashes > before ? crashes - before : 0))
	printf '%-9s %s executions in %ss, corpus %s files, crashing inputs %s (new %s), exit %s\n' \
		"$t" "${execs:-?}" "$((end - start))" "$corpus" "$crashes" "$new" "$rc"
	if [ "$rc" -ne 0 ] || [ "$new" -gt 0 ]; then
		failed=$((failed + 1))
		grep -m3 -E 'fuzz invariant violated|ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY:' "$log" | sed 's/^/    /' || true
	else
		passed=$((passed + 1))
	fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

#!/usr/bin/env bash
# bench/run.sh - rtframe against the tools a user would pick instead, in one command.
#
# Usage: bench/run.sh [--quick] [--out DIR] [--build DIR] [--keep] [--only STEPS]
#   --quick      the CI smoke run: short runs, one repetition where the full run
#                does three; finishes in under two minutes. No thresholds are
#                asserted: it only checks that every step printed a number or
#                "skipped: <why>" (exit 1 if a step produced neither).
#   --out DIR    write DIR/latest.json and DIR/latest.md (default: bench/results/,
#                the published full run; a --quick run without --out writes to
#                BUILD/bench-quick/ instead, so it never replaces the published one)
#   --build DIR  the meson build directory holding rtframe and the bench programs
#                (default: $MESON_BUILD_ROOT under `ninja bench`, else ./build);
#                outside ninja, the needed targets are (re)built first
#   --keep       keep the working directory (run directories, traces, peer logs)
#   --only LIST  run only these steps, comma-separated: release,rtapp,trace,plant,
#                read,sim,memory
# Also: `ninja -C BUILD bench` (full) and `ninja -C BUILD bench-quick`.
#
# Each comparison runs rtframe and its peer in the same invocation, back to back
# (A B A B ...), with the same settings, and reports the medians of the per-run
# figures and the ratio rtframe / peer. See bench/README.md for what every number
# means. The real-time steps need root (SCHED_FIFO, SCHED_DEADLINE, mlockall); as
# another user they are reported as skipped.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/.." && pwd)
build=""
args=()
quick=0
out_given=0
while [ $# -gt 0 ]; do
	case "$1" in
	--quick) quick=1; args+=("$1") ;;
	--keep) args+=("$1") ;;
	--out) [ $# -ge 2 ] || { echo "bench/run.sh: --out needs a directory" >&2; exit 2; }
		out_given=1; args+=("$1" "$2"); shift ;;
	--only) [ $# -ge 2 ] || { echo "bench/run.sh: --only needs a list" >&2; exit 2; }
		args+=("$1" "$2"); shift ;;
	--build) [ $# -ge 2 ] || { echo "bench/run.sh: --build needs a directory" >&2; exit 2; }
		build=$2; shift ;;
	-h|--help) sed -n '2,27p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
	*) echo "bench/run.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
	esac
	shift
done

if [ -z "$build" ]; then
	build=${MESON_BUILD_ROOT:-$src/build}
fi
if [ ! -f "$build/build.ninja" ]; then
	echo "bench/run.sh: $build is not a meson build directory; configure one first:" >&2
	echo "    meson setup build && ninja -C build    (or ./setup.sh --no-run)" >&2
	exit 2
fi
build=$(cd "$build" && pwd)

# Outside `ninja bench` (which builds its dependencies first), build what we run.
if [ -z "${MESON_BUILD_ROOT:-}" ]; then
	targets=(rtframe bench/bench_plant bench/bench_sim bench/bench_analysis)
	if ninja -C "$build" -t targets all 2>/dev/null | grep -q '^bench/bench_trace:'; then
		targets+=(bench/bench_trace)
	fi
	ninja -C "$build" "${targets[@]}" >/dev/null ||
		{ echo "bench/run.sh: building ${targets[*]} in $build failed" >&2; exit 1; }
fi

if [ "$quick" -eq 1 ] && [ "$out_given" -eq 0 ]; then
	args+=(--out "$build/bench-quick")
fi

command -v python3 >/dev/null ||
	{ echo "bench/run.sh: python3 is needed (it comes with meson)" >&2; exit 2; }
exec python3 "$here/driver.py" --source "$src" --build "$build" "${args[@]}"

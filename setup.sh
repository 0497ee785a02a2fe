#!/usr/bin/env bash
# setup.sh - first command of the quick start (README.md): on Debian bookworm, install
# the packages rtframe needs, configure and build it with meson, and run the paper's
# scenario (configs/paper.yaml: the quadrotor plant as a 25 ms task for 20 s).
#
# Usage: ./setup.sh [--no-run] [--build-dir DIR] [--werror]
#   --no-run      install and build only
#   --build-dir   build directory (default: build)
#   --werror      treat compiler warnings as errors (the default when CI=true)
# Needs root (or sudo) for apt-get and for real-time scheduling policies.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
build=build
run=1
werror=false
[ "${CI:-}" = "true" ] && werror=true
while [ $# -gt 0 ]; do
	case "$1" in
	--no-run) run=0 ;;
	--build-dir) build=$2; shift ;;
	--werror) werror=true ;;
	-h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
	*) echo "setup.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
	esac
	shift
done

packages=(build-essential pkg-config meson ninja-build libcyaml-dev libyaml-dev
	liblttng-ust-dev liblttng-ctl-dev lttng-tools babeltrace2 libbabeltrace2-dev
	gnuplot-nox rt-tests rt-app clang libclang-rt-14-dev python3 chromium
	libtracefs-dev libtraceevent-dev libtracecmd-dev trace-cmd zlib1g-dev)

sudo=""
[ "$(id -u)" -ne 0 ] && sudo=sudo
missing=()
for p in "${packages[@]}"; do
	dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
	echo "setup.sh: installing ${missing[*]}"
	$sudo apt-get update -qq
	DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

cd "$here"
if [ -f "$build/build.ninja" ]; then
	meson configure "$build" -Dwerror="$werror" >/dev/null
else
	meson setup "$build" -Dwerror="$werror"
fi
ninja -C "$build"

if [ "$run" -eq 1 ]; then
	out="runs/paper-$(date -u +%Y%m%dT%H%M%SZ)"
	echo "setup.sh: running configs/paper.yaml into $out"
	"$build/rtframe" run configs/paper.yaml --out "$out"
	"$build/rtframe" tcc "$out"
fi

#!/bin/bash
# slurm-experiment.sh - a large `rtframe experiment` as a Slurm job array (or with
# GNU parallel, or locally), merged into exactly the CSV one machine would write.
#
# How it works: `rtframe experiment --shard I/N` computes slice I of N of every
# utilization step (set j of step k always comes from the generator stream
# (seed, k, j), whatever the slice, the machine or the thread count), and
# `rtframe experiment merge` adds the slices' integer counts. The merged file is
# byte for byte the file of the unsharded run; merge refuses slices of different
# experiments, a slice given twice, or a missing one.
#
# Usage (from the source root, rtframe built in build/ unless RTFRAME says otherwise):
#
#   bench/slurm-experiment.sh submit [N]   submit an array of N slices (default 32)
#                                          and a merge job that runs when all succeed
#   bench/slurm-experiment.sh merge        merge $OUT/part-*.csv into $OUT/acc.csv (+ .svg)
#   bench/slurm-experiment.sh local [N]    the same without Slurm: N slices with GNU
#                                          parallel when installed (else one after the
#                                          other), then the merge
#   sbatch --array=0-31 bench/slurm-experiment.sh
#                                          what `submit` does by hand: each array task
#                                          runs slice $SLURM_ARRAY_TASK_ID of
#                                          $SLURM_ARRAY_TASK_COUNT on
#                                          $SLURM_CPUS_PER_TASK OpenMP threads
#
# Environment:
#   RTFRAME  the rtframe binary (default build/rtframe)
#   OUT      result directory (default results/experiment)
#   ARGS     the experiment's options; every slice must get the same ones
#            (default: 10 000 sets per step of 10 tasks, U = 0.5 .. 1.0, the standard
#            tests, seed 1)
#
# The same with GNU parallel by hand, on several machines sharing $OUT:
#   seq 0 63 | parallel -j 8 --sshloginfile hosts.txt \
#       "$RTFRAME experiment $ARGS --shard {}/64 --quiet --out $OUT/part-{}.csv"
#   $RTFRAME experiment merge $OUT/part-*.csv --out $OUT/acc.csv --plot $OUT/acc.svg
#
#SBATCH --job-name=rtframe-experiment
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=slurm-rtframe-%A_%a.out
set -euo pipefail

RTFRAME=${RTFRAME:-build/rtframe}
OUT=${OUT:-results/experiment}
ARGS=${ARGS:---util 0.5:1.0:0.05 --sets 10000 --tasks 10 --seed 1 --tests rm-ll,rm-hyperbolic,rm-rta,edf,sim-rm,sim-edf}

slice() { # I N [THREADS]
	mkdir -p "$OUT"
	# shellcheck disable=SC2086 # ARGS is a list of options
	"$RTFRAME" experiment $ARGS --shard "$1/$2" ${3:+--threads "$3"} --quiet \
		--out "$OUT/part-$1.csv"
}

merge() {
	# the glob's order does not matter: merge adds counts and checks the slice indices
	"$RTFRAME" experiment merge "$OUT"/part-*.csv --out "$OUT/acc.csv" --plot "$OUT/acc.svg"
	local parts=("$OUT"/part-*.csv)
	echo "merged ${#parts[@]} slices into $OUT/acc.csv"
}

case "${1:-}" in
submit)
	n=${2:-32}
	mkdir -p "$OUT"
	jid=$(sbatch --parsable --array="0-$((n - 1))" --export=ALL,RTFRAME,OUT,ARGS "$0")
	sbatch --dependency="afterok:${jid%%;*}" --export=ALL,RTFRAME,OUT,ARGS \
		--job-name=rtframe-merge --wrap "$0 merge"
	echo "submitted array $jid ($n slices) and its merge"
	;;
merge)
	merge
	;;
local)
	n=${2:-4}
	rm -f "$OUT"/part-*.csv
	if command -v parallel >/dev/null 2>&1; then
		export RTFRAME OUT ARGS
		export -f slice
		seq 0 $((n - 1)) | parallel --halt now,fail=1 slice {} "$n"
	else
		for ((i = 0; i < n; i++)); do slice "$i" "$n"; done
	fi
	merge
	;;
"")
	: "${SLURM_ARRAY_TASK_ID:?run under sbatch --array, or use: $0 submit|merge|local}"
	slice "$SLURM_ARRAY_TASK_ID" "${SLURM_ARRAY_TASK_COUNT:?}" "${SLURM_CPUS_PER_TASK:-}"
	;;
*)
	echo "usage: $0 [submit [N] | merge | local [N]] (see the comment at the top)" >&2
	exit 2
	;;
esac

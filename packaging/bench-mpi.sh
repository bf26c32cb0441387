#!/bin/sh
# Evaluations per second of `gaitstudio-cli evolve --mpi` with 1, 2 and 3 MPI ranks (and the
# threaded run for comparison), and the ratio to 1 rank. Rank 0 runs the EA; with 1 rank it
# also evaluates, with N > 1 ranks the N-1 others do. The figure is simulations / wall time of
# the same short evolution (the result is identical for every rank count, which is checked).
#
#   packaging/bench-mpi.sh [path/to/gaitstudio-cli] [max-evaluations (60)] [Ts (0.8)]
#   RANKS="1 2 3 4" packaging/bench-mpi.sh ...
set -eu
cli=${1:-build/release/app/cli/gaitstudio-cli}
evals=${2:-60}
ts=${3:-0.8}
ranks=${RANKS:-1 2 3}
command -v mpirun >/dev/null || { echo "bench-mpi: mpirun not found" >&2; exit 1; }
[ -x "$cli" ] || { echo "bench-mpi: $cli is not an executable" >&2; exit 1; }
# --bind-to none: ranks pinned to cores cannot move away from other load on a shared machine.
# Idle ranks sleep between polls (core/mpi); this keeps Open MPI's own progress loop from
# spinning too, which matters when ranks share cores.
export OMPI_MCA_mpi_yield_when_idle=1
if [ "$(id -u)" = 0 ]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args="evolve --stage 6 --seed 3 --max-evaluations $evals --time $ts --json"

field() { # field FILE KEY: a number or string value of the top-level JSON object
    sed -n "s/.*\"$2\": *\"\{0,1\}\([^\",}]*\).*/\1/p" "$1" | head -n 1
}
rate() { # evaluations per second of a result file
    awk -v s="$(field "$1" simulations)" -v w="$(field "$1" wall_s)" 'BEGIN { printf "%.3f", s / w }'
}

"$cli" $args --threads 1 >"$tmp/t1.json"
"$cli" $args --threads 2 >"$tmp/t2.json"
printf "bench-mpi: stage 6, seed 3, %s evaluations (%s simulated), Ts = %s s, %s cores\n" \
    "$(field "$tmp/t1.json" evaluations)" "$(field "$tmp/t1.json" simulations)" "$ts" "$(nproc)"
printf "  threads 1: %8s evaluations/s\n" "$(rate "$tmp/t1.json")"
printf "  threads 2: %8s evaluations/s\n" "$(rate "$tmp/t2.json")"
base=""
for n in $ranks; do
    mpirun --oversubscribe --bind-to none -n "$n" "$cli" $args --mpi >"$tmp/m$n.json" 2>"$tmp/m$n.err" ||
        { cat "$tmp/m$n.err" >&2; exit 1; }
    r=$(rate "$tmp/m$n.json")
    [ -n "$base" ] || base=$r
    same=same
    [ "$(field "$tmp/m$n.json" best_speed_mps)" = "$(field "$tmp/t1.json" best_speed_mps)" ] || same=DIFFERENT
    printf "  %d rank(s): %8s evaluations/s  (%s x 1 rank; result %s as threads)\n" "$n" "$r" \
        "$(awk -v a="$r" -v b="$base" 'BEGIN { printf "%.2f", a / b }')" "$same"
done

#!/usr/bin/env bash
# Parameter sweep on a Slurm cluster: a job array with one task per shard, then a merge job (run
# only if every task succeeded) that checks every case is present exactly once and writes the
# table the unsharded sweep would have written, byte for byte.
#
#   bash docs/slurm-sweep.sh             # on the login node: submits the array and the merge
#
# Task i runs `heavelab-cli sweep --shard i/N`: the contiguous block i of N of the case list
# (first --param outer, last inner), on the cores Slurm gave it; its file opens with the study
# identity (# heavelab-cli sweep 1, # study:, # definition:, # shard:). `heavelab-cli merge`
# refuses, with exit 2 and a one-line reason, a missing case (a lost task), a duplicate, or a part
# file of another study (another sweep, an operability study) left in the directory.
#SBATCH --job-name=heavelab-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=sweep-%A_%a.log
set -euo pipefail

CLI=${HEAVELAB_CLI:-heavelab-cli}
OUT=${SWEEP_DIR:-$PWD/sweep}
SHARDS=${SWEEP_SHARDS:-16}
STUDY=(--preset A3 --set sub_on=true --param k6=3.6e5:3.6e6:20:log --param k_bs=1e4:1e5:20:log)

case "${1:-submit}" in
submit)
    mkdir -p "$OUT"
    jid=$(sbatch --parsable --array="1-${SHARDS}" "$0" shard)
    sbatch --dependency="afterok:${jid}" --job-name=heavelab-merge --cpus-per-task=1 \
        --output=sweep-merge-%j.log "$0" merge
    echo "submitted array ${jid} (${SHARDS} shards) and its merge into ${OUT}/all.csv"
    ;;
shard)
    # exit 3 if a case failed: its row says why, and afterok then holds the merge back
    "$CLI" sweep "${STUDY[@]}" -j "${SLURM_CPUS_PER_TASK:-1}" -q \
        --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" --out "${OUT}/part-${SLURM_ARRAY_TASK_ID}.csv"
    ;;
merge)
    # every part file; merge itself checks that together they are the whole study, once
    "$CLI" merge "${OUT}"/part-*.csv -o "${OUT}/all.csv"
    ;;
*)
    echo "usage: bash $0 [submit|shard|merge]" >&2
    exit 2
    ;;
esac

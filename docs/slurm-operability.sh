#!/usr/bin/env bash
# Operability study on a Slurm cluster: a job array with one task per shard, then a merge job
# (run only if every task succeeded) that checks every case is present exactly once and writes
# the table the unsharded run would have written, byte for byte.
#
#   bash docs/slurm-operability.sh       # on the login node: submits the array and the merge
#
# Task i runs `heavelab-cli operability --shard i/N`: the contiguous block i of N of the case
# list (Hs outer, Tp, seed inner; seed = the scenario's seed + j), on the cores Slurm gave it.
# `heavelab-cli merge` refuses, with exit 2 and a one-line reason, a missing case (a lost task),
# a duplicate, or a part file of another study left in the directory.
#SBATCH --job-name=heavelab-op
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=op-%A_%a.log
set -euo pipefail

CLI=${HEAVELAB_CLI:-heavelab-cli}
OUT=${OP_DIR:-$PWD/operability}
SHARDS=${OP_SHARDS:-16}
STUDY=(--preset J1 --hs 0.5:3.0:11 --tp 5:15:11 --seeds 10 --criterion 'bit_pp_kN<=10')

case "${1:-submit}" in
submit)
    mkdir -p "$OUT"
    jid=$(sbatch --parsable --array="1-${SHARDS}" "$0" shard)
    sbatch --dependency="afterok:${jid}" --job-name=heavelab-merge --cpus-per-task=1 \
        --output=op-merge-%j.log "$0" merge
    echo "submitted array ${jid} (${SHARDS} shards) and its merge into ${OUT}/all.csv"
    ;;
shard)
    "$CLI" operability "${STUDY[@]}" -j "${SLURM_CPUS_PER_TASK:-1}" \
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

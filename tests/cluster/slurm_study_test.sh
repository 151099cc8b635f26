#!/usr/bin/env bash
# A study on a real Slurm cluster, as a user submits it: a single-node cluster (munged, slurmctld,
# slurmd with 2 CPUs, on 127.0.0.1; tests/cluster/slurm_cluster.sh) runs docs/slurm-study.sh.
# Checks, for an operability study and a sweep:
#   - the job array and its merge give the table the unsharded run writes, byte for byte;
#   - a failed shard is reported by its array index; the merge waits; `merge` by hand refuses
#     the gap in one line; a resubmitted shard fills it and the merge then gives the same table;
#   - every daemon started is stopped, also when a check fails.
# usage: slurm_study_test.sh HEAVELAB_CLI SLURM_STUDY_SCRIPT      (exit 77: Slurm not installed)
set -euo pipefail
cli="$1"; script="$2"
for p in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$p" >/dev/null || { echo "SKIP: $p not installed (Debian: munge slurmctld slurmd slurm-client)"; exit 77; }
done
here="$(cd "$(dirname "$0")" && pwd)"
# shellcheck source=slurm_cluster.sh
source "$here/slurm_cluster.sh"
work="$(mktemp -d)"
cluster="$work/cluster"
cleanup() {
  slurm_cluster_stop "$cluster"
  local left
  left="$(pgrep -f -- "$cluster" || true)"
  [ -z "$left" ] || { echo "FAIL: daemons still running: $left" >&2; exit 1; }
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$cluster"/log/*.log; do echo "== $f"; tail -n 20 "$f"; done >&2; exit 1; }

t0=$SECONDS
slurm_cluster_start "$cluster" || fail "the cluster did not start"
echo "cluster up in $((SECONDS - t0)) s: $(sinfo -h -N -o '%N %c CPUs %T')"
export HEAVELAB_CLI="$cli"
cd "$work"

# --- an operability study, 8 cases in 4 shards, one of which fails the first time ---
op=(operability --preset J1 --hs 0.8,1.6 --tp 7,11 --seeds 2 --t-end 150 --criterion 'bit_pp_kN<=10')
t1=$SECONDS
"$cli" "${op[@]}" -q -j 2 --out "$work/op-single.csv" >/dev/null
single=$((SECONDS - t1))
[ "$("$cli" "${op[@]}" --count-shards 2)" = 4 ] || fail "--count-shards 2 of 8 cases is not 4"

mkdir -p "$work/op" && mkdir "$work/op/part-3.csv"  # shard 3 cannot write its part
t2=$SECONDS
bash "$script" submit "$work/op" --cases-per-shard 2 -- "${op[@]}" | tee submit.txt
grep -q '(4 shards)' submit.txt || fail "the array is not 4 shards"
if bash "$script" wait "$work/op"; then fail "wait succeeded with a failed shard"; fi
if bash "$script" status "$work/op" >status.txt; then fail "status exit 0 with a failed shard"; fi
cat status.txt
grep -q '^shard 3: FAILED (exit [1-9][0-9]*), log .*/logs/shard-3.log: .*part-3.csv' status.txt ||
  fail "status does not name shard 3 as failed with its log and reason"
[ "$(grep -c '^shard [124]: COMPLETED$' status.txt)" = 3 ] || fail "shards 1, 2, 4 not COMPLETED"
grep -q '^merge job [0-9]*: PENDING (a shard failed: resubmit it)' status.txt ||
  fail "the merge does not wait for the failed shard"
[ ! -e "$work/op/all.csv" ] || fail "a merged table exists despite the gap"
if "$cli" merge "$work"/op/part-[124].csv -o "$work/gap.csv" 2>gap.txt; then fail "merge accepted a gap"; fi
[ "$(wc -l <gap.txt)" = 1 ] || fail "merge's refusal is not one line: $(cat gap.txt)"
grep -qi 'missing' gap.txt || fail "merge's refusal does not say what is missing: $(cat gap.txt)"
echo "merge refuses the gap: $(cat gap.txt)"

rmdir "$work/op/part-3.csv"
bash "$script" resubmit "$work/op" 3
bash "$script" wait "$work/op" || { bash "$script" status "$work/op" || true; fail "the resubmitted study did not merge"; }
bash "$script" status "$work/op" | tee status.txt
grep -q '^shard 3: COMPLETED$' status.txt || fail "shard 3 not COMPLETED after resubmission"
cmp "$work/op/all.csv" "$work/op-single.csv" || fail "merged operability table differs from the unsharded run"
cluster_op=$((SECONDS - t2))

# --- a sweep, 6 cases in 2 shards ---
sw=(sweep --preset A3 --set sub_on=true --param k6=3.6e5:3.6e6:3:log --param k_bs=1e4,1e5 --t-end 150)
t3=$SECONDS
"$cli" "${sw[@]}" -q -j 2 --out "$work/sw-single.csv"
single_sw=$((SECONDS - t3))
t4=$SECONDS
bash "$script" submit "$work/sw" --cases-per-shard 3 -- "${sw[@]}"
bash "$script" wait "$work/sw" || { bash "$script" status "$work/sw" || true; fail "the sweep did not merge"; }
cmp "$work/sw/all.csv" "$work/sw-single.csv" || fail "merged sweep table differs from the unsharded run"
[ -s "$work/sw/logs/shard-1.log" ] || [ -e "$work/sw/logs/shard-1.log" ] || fail "no per-task log"
cluster_sw=$((SECONDS - t4))

echo "wall times: operability 8 cases: one machine ${single} s, cluster ${cluster_op} s (with a failure and a resubmission);" \
     "sweep 6 cases: one machine ${single_sw} s, cluster ${cluster_sw} s; cluster start $((t1 - t0)) s"
echo PASS

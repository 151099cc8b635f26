#!/usr/bin/env bash
# A HeaveLab study, a parameter sweep or an operability study, on a Slurm cluster: a job array
# with one task per shard (`heavelab-cli ... --shard i/N`), then a merge job that Slurm starts
# only when every task succeeded (`--dependency=afterok`). `heavelab-cli merge` checks that the
# parts are the whole study, each case once, and writes the table the unsharded run writes, byte
# for byte; it refuses a gap (a failed or lost shard) in one line, naming the missing cases.
#
#   bash slurm-study.sh submit DIR [--cases-per-shard K] [--cpus-per-task C] [--time T]
#                                  [--partition P] -- sweep|operability STUDY-OPTIONS...
#   bash slurm-study.sh wait DIR            until none of the study's jobs can still run;
#                                           exit 0 when the merge has written DIR/all.csv
#   bash slurm-study.sh status DIR          every shard's state (a failed one by its array
#                                           index, exit code and log), and the merge's
#   bash slurm-study.sh resubmit DIR I[,J...]   those shards again, and a new merge
#
# DIR (new, on a file system every node sees) receives: study (the heavelab-cli arguments, one
# per line), shards (N), jobs (the Slurm job ids), part-I.csv, all.csv, and logs/shard-I.log and
# logs/merge-JOBID.log. The array's size comes from the study itself: `heavelab-cli sweep|
# operability ... --count-shards K` prints the number of shards of at most K cases (default 4).
# HEAVELAB_CLI names the program (default: heavelab-cli on PATH); sbatch passes it to the jobs.
set -euo pipefail

CLI=${HEAVELAB_CLI:-heavelab-cli}
die() { echo "slurm-study: $*" >&2; exit 2; }
jobId() { echo "${1%%;*}"; }  # sbatch --parsable prints "id" or "id;cluster"

studyArgs() { mapfile -t STUDY <"$1/study"; }

submitMerge() {  # submitMerge DIR ARRAY_JOB: the merge, after every task of that array succeeded
  local dir="$1" array="$2" mid
  mid=$(jobId "$(sbatch --parsable --dependency="afterok:${array}" --job-name=heavelab-merge \
    --cpus-per-task=1 --output="${dir}/logs/merge-%j.log" "$SELF" merge "$dir")")
  echo "merge ${mid}" >>"${dir}/jobs"
  echo "$mid"
}

submitArray() {  # submitArray DIR INDICES: an array of shard tasks with the study's resources
  local dir="$1" indices="$2" res
  mapfile -t res <"${dir}/resources"
  jobId "$(sbatch --parsable --array="$indices" "${res[@]}" --job-name="heavelab-${STUDY[0]}" \
    --output="${dir}/logs/shard-%a.log" "$SELF" shard "$dir")"
}

# state of every job of the study, one "kind id index state exit reason" line per task, the
# later submission of a shard last; from scontrol (recent jobs) or else sacct (accounting)
jobStates() {
  local dir="$1" kind id line
  while read -r kind id; do
    if line=$(scontrol -o show job "$id" 2>/dev/null) && [ -n "$line" ]; then
      while read -r line; do
        local idx state code reason
        idx=$(sed -n 's/.*ArrayTaskId=\([^ ]*\).*/\1/p' <<<"$line")
        state=$(sed -n 's/.*JobState=\([^ ]*\).*/\1/p' <<<"$line")
        code=$(sed -n 's/.* ExitCode=\([0-9]*\):.*/\1/p' <<<"$line")
        reason=$(sed -n 's/.* Reason=\([^ ]*\).*/\1/p' <<<"$line")
        echo "$kind $id ${idx:--} $state ${code:-0} ${reason:-None}"
      done <<<"$line"
    elif line=$(sacct -n -X -P -j "$id" -o JobID,State,ExitCode 2>/dev/null) && [ -n "$line" ]; then
      while IFS='|' read -r jid state code; do
        local idx=-
        [[ $jid == *_* ]] && idx=${jid#*_}
        echo "$kind $id $idx ${state%% *} ${code%%:*} None"
      done <<<"$line"
    else
      echo "$kind $id - UNKNOWN 0 None"
    fi
  done <"${dir}/jobs"
}

case "${1:-}" in
submit)
  [ $# -ge 2 ] || die "usage: submit DIR [options] -- sweep|operability STUDY-OPTIONS..."
  dir="$2"; shift 2
  perShard=4; res=(--cpus-per-task=2)
  while [ $# -gt 0 ] && [ "$1" != -- ]; do
    case "$1" in
      --cases-per-shard) perShard="$2"; shift 2 ;;
      --cpus-per-task | --time | --partition) res+=("$1=$2"); shift 2 ;;
      *) die "unknown option '$1' (expected --cases-per-shard, --cpus-per-task, --time, --partition, then --)" ;;
    esac
  done
  [ "${1:-}" = -- ] || die "the study follows '--': -- sweep|operability STUDY-OPTIONS..."
  shift
  case "${1:-}" in sweep | operability) ;; *) die "the study is 'sweep' or 'operability', not '${1:-}'" ;; esac
  for a in "$@"; do [[ $a != *$'\n'* ]] || die "a study argument holds a line break"; done
  [ ! -e "${dir}/study" ] || die "${dir} already holds a study: choose a new directory"
  mkdir -p "${dir}/logs"
  dir=$(cd "$dir" && pwd)
  # counting the shards also checks the study: a bad option fails here, before any job
  shards=$("$CLI" "$@" --count-shards "$perShard")
  printf '%s\n' "$@" >"${dir}/study"
  printf '%s\n' "${res[@]}" >"${dir}/resources"
  echo "$shards" >"${dir}/shards"
  SELF=$(realpath "$0")
  STUDY=("$@")
  aid=$(submitArray "$dir" "1-${shards}")
  echo "array ${aid}" >>"${dir}/jobs"
  mid=$(submitMerge "$dir" "$aid")
  echo "submitted ${1} in ${dir}: array job ${aid} (${shards} shards), merge job ${mid}"
  ;;
shard)
  dir="$2"; studyArgs "$dir"
  shards=$(cat "${dir}/shards")
  # each task writes only its own part; exit 3 when a case failed (its row says why), and
  # afterok then holds the merge back
  exec "$CLI" "${STUDY[@]}" -q -j "${SLURM_CPUS_PER_TASK:-1}" \
    --shard "${SLURM_ARRAY_TASK_ID}/${shards}" --out "${dir}/part-${SLURM_ARRAY_TASK_ID}.csv"
  ;;
merge)
  dir="$2"
  exec "$CLI" merge "${dir}"/part-*.csv -o "${dir}/all.csv"
  ;;
wait)
  dir="$2"; [ -s "${dir}/jobs" ] || die "${dir}: no study submitted there"
  ids=$(awk '{print $2}' "${dir}/jobs" | paste -sd,)
  # pending on a dependency that can no longer be met (a shard failed) is not going to run
  while squeue -h -j "$ids" -o '%T %r' 2>/dev/null | grep -qv '^PENDING DependencyNeverSatisfied'; do
    sleep 1
  done
  [ -s "${dir}/all.csv" ] && jobStates "$dir" | awk '$1 == "merge"' | tail -n 1 | grep -q ' COMPLETED '
  ;;
status)
  dir="$2"; [ -s "${dir}/jobs" ] || die "${dir}: no study submitted there"
  echo "study in ${dir}: $(head -n 1 "${dir}/study"), $(cat "${dir}/shards") shards"
  states=$(jobStates "$dir")
  # the latest submission of each shard decides its state (a pending array is one range line)
  while read -r _ _ idx state code _; do
    line="shard ${idx}: ${state}"
    case "$state" in
      COMPLETED | PENDING | RUNNING | CONFIGURING | COMPLETING) ;;
      *) line+=" (exit ${code}), log ${dir}/logs/shard-${idx}.log"
         last=$(grep -v '^$' "${dir}/logs/shard-${idx}.log" 2>/dev/null | tail -n 1 || true)
         [ -n "$last" ] && line+=": ${last}" ;;
    esac
    echo "$line"
  done < <(awk '$1 == "array" && $3 != "-" {last[$3] = $0} END {for (i in last) print last[i]}' \
             <<<"$states" | sort -k3,3n)
  read -r _ mid _ mstate _ mreason < <(awk '$1 == "merge"' <<<"$states" | tail -n 1)
  line="merge job ${mid}: ${mstate}"
  [ "$mreason" = DependencyNeverSatisfied ] && line+=" (a shard failed: resubmit it)"
  echo "$line"
  [ "$mstate" = COMPLETED ] && [ -s "${dir}/all.csv" ] && echo "merged table: ${dir}/all.csv"
  [ "$mstate" = COMPLETED ]
  ;;
resubmit)
  [ $# -eq 3 ] || die "usage: resubmit DIR I[,J...]"
  dir="$2"; studyArgs "$dir"
  [[ $3 =~ ^[0-9]+(,[0-9]+)*$ ]] || die "shards '$3': expected array indices I[,J...]"
  shards=$(cat "${dir}/shards")
  for i in ${3//,/ }; do ((i >= 1 && i <= shards)) || die "shard ${i}: the study has shards 1..${shards}"; done
  SELF=$(realpath "$0")
  # the old merge waits for the failed array forever: cancel it, merge after the new tasks
  while read -r _ id _ state _; do
    [ "$state" = PENDING ] && scancel "$id"
  done < <(jobStates "$dir" | awk '$1 == "merge"')
  aid=$(submitArray "$dir" "$3")
  echo "array ${aid}" >>"${dir}/jobs"
  mid=$(submitMerge "$dir" "$aid")
  echo "resubmitted shards ${3}: array job ${aid}, merge job ${mid}"
  ;;
*)
  sed -n '2,24s/^# \{0,1\}//p' "$0" >&2
  exit 2
  ;;
esac

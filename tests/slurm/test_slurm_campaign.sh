#!/usr/bin/env bash
# A campaign on a real Slurm: starts munged, slurmctld and slurmd on this machine
# (slurm_cluster.sh, a single-node cluster whose files all live in a temporary folder), submits
# a small campaign as one job array, requeues one running array task (Slurm sends it SIGTERM,
# as on preemption) and checks that it continues from its checkpoint, waits, merges, checks
# that the merged result equals a local `campaign run` of the same campaign, that a resubmission
# has nothing to do, and that `campaign verify` finds the results identical. Stops the daemons
# it started, however it ends.
#
#   tests/slurm/test_slurm_campaign.sh MANIPULATOR_CLI RESOURCE_DIR
#
# Needs root (slurmd starts jobs as their owner) and the packages slurm-wlm and munge
# (scripts/install-deps.sh). Without root it exits 77, which ctest reports as skipped, with
# the reason; a missing package is a failure.
set -euo pipefail
cli=$(realpath "$1")
resources=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)

if [ "$(id -u)" != 0 ]; then
  echo "skipped: starting slurmd needs root (run the tests as root, e.g. in CI)"
  exit 77
fi
for program in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$program" >/dev/null ||
    { echo "error: $program is not installed (scripts/install-deps.sh installs slurm-wlm and munge)" >&2; exit 1; }
done

work=$(mktemp -d /tmp/ms-slurm-test.XXXXXX)
cluster=$work/cluster
finish() {
  status=$?
  "$here/slurm_cluster.sh" stop "$cluster" >/dev/null 2>&1 || true
  if [ "$status" -ne 0 ]; then
    echo "== the Slurm test failed (status $status); logs:" >&2
    tail -n 30 "$cluster"/log/*.log 2>/dev/null >&2 || true
    tail -n 30 "$work"/slurm/slurm/*.out 2>/dev/null >&2 || true
  fi
  rm -rf "$work"
  exit "$status"
}
trap finish EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
step() { echo "== $(date +%T) $*"; }

step "starting a single-node Slurm"
"$here/slurm_cluster.sh" start "$cluster"
eval "$("$here/slurm_cluster.sh" env "$cluster")"
sinfo

# Six tiny runs and one that runs for seconds (the one requeued while it runs).
cat >"$work/campaign.json" <<EOF
{"campaign": "slurm-test", "project": "$resources/examples/thesis-plate.json",
 "settings": {"population": 12, "generations": 5},
 "variants": {"long": {"population": 30, "generations": 12000}},
 "axes": {"algorithm": ["evonorm", "nsga2"], "seed": [1, 2, 3]},
 "runs": [{"variant": "long", "seed": 7}]}
EOF
"$cli" campaign plan "$work/campaign.json" -o "$work/slurm"
"$cli" campaign plan "$work/campaign.json" -o "$work/local"
long=$(cd "$work/slurm/jobs" && ls -d 0006-*)
[ -n "$long" ] || fail "no job 6 in the plan"

step "submitting the job array"
job=$("$cli" campaign slurm "$work/slurm" --partition campaign --time 00:10:00 --submit)
[[ $job =~ ^[0-9]+$ ]] || fail "campaign slurm --submit printed '$job', not a job id"
grep -q '^#SBATCH --array=0-6$' "$work/slurm/campaign.sbatch" || fail "the array is not 0-6"

# Wait until the long task runs and has written a checkpoint or made progress, then requeue
# it: Slurm sends SIGTERM, the job writes its checkpoint and exits; Slurm runs it again.
step "waiting for array task 6 to run"
for _ in $(seq 600); do
  state=$(squeue -h -j "${job}_6" -o %T 2>/dev/null || true)
  [ "$state" = RUNNING ] && break
  sleep 0.1
done
[ "$state" = RUNNING ] || fail "array task 6 is '$state', not RUNNING, after 60 s"
sleep 2
step "requeueing array task 6 while it runs"
scontrol requeue "${job}_6"

step "waiting for the array to finish"
for _ in $(seq 1800); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$job")" ] || { squeue; fail "the array has not finished after 6 minutes"; }
"$cli" campaign status "$work/slurm" || fail "campaign status: not every job finished"

out=$(cat "$work"/slurm/slurm/*_6.out)
echo "$out"
grep -q "stopped after" <<<"$out" || fail "array task 6 was not stopped by the requeue's SIGTERM"
grep -q "continued from generation" <<<"$out" || fail "array task 6 did not continue from its checkpoint"

step "resubmitting: nothing is left to run"
again=$("$cli" campaign slurm "$work/slurm" --submit 2>&1)
grep -q "nothing to submit" <<<"$again" || fail "a resubmission found work: $again"

step "the same campaign on this machine"
"$cli" campaign run "$work/local" --jobs 2
"$cli" campaign merge "$work/slurm" -o "$work/merged-slurm" >/dev/null
"$cli" campaign merge "$work/local" -o "$work/merged-local" >/dev/null
for f in summary.csv summary.json pareto.csv best-designs.json; do
  cmp "$work/merged-slurm/$f" "$work/merged-local/$f" || fail "$f differs between Slurm and the local run"
done
cat "$work/merged-slurm/summary.txt"

step "verifying two finished jobs by re-running them"
"$cli" campaign verify "$work/slurm" --sample 2

step "stopping the daemons"
"$here/slurm_cluster.sh" stop "$cluster"
! pgrep -f "$cluster/slurm.conf" >/dev/null || fail "a daemon of the test cluster still runs"
echo "the Slurm campaign test passed"

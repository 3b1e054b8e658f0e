#!/usr/bin/env bash
# `bench run --launcher slurm` against a real single-node SLURM cluster (tools/slurm-local): a
# sweep of two cells submitted as one array job (submitted again at once: nothing, both cells are
# queued or running), one array task cancelled with scancel while it
# runs, `bench status` naming it failed, the same command resubmitting only that cell, and the
# records then equal, byte for byte, to those of the same sweep run in one process; `bench
# report` reads the folder. The daemons are stopped however the test ends.
# Usage: slurm_sweep_test.sh BENCH_EXE SOURCE_DIR   (ctest: label slurm; exit 77 = skipped)
set -euo pipefail
bench="$1"
root="$2"
for t in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$t" >/dev/null || { echo "SKIP: $t is not installed (tools/setup installs slurm-wlm and munge)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "SKIP: tools/slurm-local runs slurmd, which needs root"; exit 77; }

t0=$(date +%s)
work="$(mktemp -d "${TMPDIR:-/tmp}/mb-slurm.XXXXXX")"
cleanup() {
  local rc=$?
  if [ "$rc" -ne 0 ]; then
    for f in "$work"/slurm/logs/* "$work"/cluster/log/slurmctld.log "$work"/cluster/log/slurmd.log; do
      [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }
    done
  fi
  "$root/tools/slurm-local" stop "$work/cluster" || true
  rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() { grep -qF -- "$1" <<<"$2" || fail "expected '$1' in:"$'\n'"$2"; }

"$root/tools/slurm-local" start "$work/cluster"
export SLURM_CONF="$work/cluster/slurm.conf"

# Two cells (the state policy and a random ResNet-18 at 32 px on drawer-close), two runs each.
args=(--tasks metaworld/drawer-close --encoder state,resnet18:random --demos 2 --seeds 2
  --set train_steps=300 --set eval_episodes=2 --set eval_envs=2 --set image_size=32
  --set encoder_input_size=32 --set sim_threads=1 --set encoder_threads=1)
"$bench" run "${args[@]}" --cache "$work/cache-local" --out "$work/local" >"$work/local.log" 2>&1 ||
  { cat "$work/local.log"; fail "the sweep in one process failed"; }
t_local=$(date +%s)

submit() {
  "$bench" run "${args[@]}" --cache "$work/cache-slurm" --out "$work/slurm" --launcher slurm --max-parallel 1 \
    --time 10:00 --cpus-per-task 1
}
task_state() { squeue -h -r -t all -j "$1" -o '%i|%T' | sed -n "s/^$1_$2|//p"; }
wait_job() {  # until no task of job $1 is queued or running (at most 600 s)
  for _ in $(seq 3000); do
    [ -z "$(squeue -h -r -j "$1" -t PENDING,RUNNING,CONFIGURING,COMPLETING -o %i 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  fail "job $1 still queued or running after 600 s"
}

out="$(submit)"
echo "$out"
expect "2 of 2 cells (array 0-1)" "$out"
job="$(sed -n 's/.*submitted job \([0-9]*\):.*/\1/p' <<<"$out")"
[ -n "$job" ] || fail "no job id in: $out"
[ -f "$work/slurm/cells.json" ] || fail "no manifest"
[ -f "$work/slurm/slurm/sweep.sbatch" ] || fail "no batch script"
# The same command while the job queues or runs both cells submits nothing.
out="$(submit)"
expect "nothing to submit: every unfinished cell is queued or running" "$out"

# Cancel cell 1's array task as soon as it runs (its process needs seconds before its first record).
for _ in $(seq 3000); do
  state="$(task_state "$job" 1)"
  [ "$state" = RUNNING ] && break
  case "$state" in COMPLETED | FAILED | CANCELLED | TIMEOUT) fail "task ${job}_1 ended ($state) before it was seen running" ;; esac
  sleep 0.2
done
[ "$state" = RUNNING ] || fail "task ${job}_1 did not start"
# SLURM reports RUNNING once the task is allocated, before slurmd has started its script; a
# cancel that arrives in between is recorded (CANCELLED) but the script still starts and runs to
# the end. Cancel only once the cell's own process runs (the script execs `bench run ... --cell 1`).
for _ in $(seq 3000); do
  pgrep -f -- "--out $work/slurm --cell 1\$" >/dev/null && break
  sleep 0.05
done
pgrep -f -- "--out $work/slurm --cell 1\$" >/dev/null || fail "the process of cell 1 did not start"
scancel "${job}_1"
wait_job "$job"
status="$("$bench" status "$work/slurm")"
echo "$status"
expect "2 cells: 1 done, 0 running, 0 pending, 1 failed" "$status"
expect "CANCELLED" "$status"
expect "--launcher slurm" "$status"

out="$(submit)"
echo "$out"
expect "1 of 2 cells (array 1)" "$out"
job2="$(sed -n 's/.*submitted job \([0-9]*\):.*/\1/p' <<<"$out")"
wait_job "$job2"
status="$("$bench" status "$work/slurm")"
echo "$status"
expect "2 cells: 2 done, 0 running, 0 pending, 0 failed" "$status"
out="$(submit)"
expect "nothing to submit: every cell is done" "$out"

diff -r "$work/local/records" "$work/slurm/records" || fail "the records differ from those of the sweep in one process"
[ "$(find "$work/local/records" -name '*.json' | wc -l)" -eq 4 ] || fail "expected 4 records"
"$bench" report "$work/slurm" --out "$work/report" --bootstrap 100 >"$work/report.log" 2>&1 ||
  { cat "$work/report.log"; fail "bench report failed on the SLURM run folder"; }
t1=$(date +%s)
echo "PASS: the sweep in one process $((t_local - t0)) s (cluster start included); through SLURM (two submissions, one cancel) $((t1 - t_local)) s; $((t1 - t0)) s in all"

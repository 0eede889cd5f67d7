#!/usr/bin/env bash
# studyrun submit on a real single-node Slurm (scripts/slurm/start-slurm.sh):
# a 20,000-case analytic study and a small transient study as 4-task arrays,
# each merged by its dependent job; the merged databases must equal the
# single-machine runs view by view. Stops every daemon it started, by pid.
# Skipped, with one line saying why, where Slurm cannot run (not root, no
# packages); run by scripts/test.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$root/build/bin/studyrun}"
bin="$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")"  # the test works in its own folder
skip() { echo "slurm test: skipped ($*)"; exit 0; }
[ "$(id -u)" = 0 ] || skip "needs root to start munged, slurmctld and slurmd"
work="$(mktemp -d)"
export SLURM_CI_DIR="$work/slurm" SLURM_CONF="$work/slurm/slurm.conf"
cleanup() { "$root/scripts/slurm/stop-slurm.sh" >/dev/null 2>&1 || true; rm -rf "$work"; }
trap cleanup EXIT
"$root/scripts/slurm/start-slurm.sh" > "$work/start.log" 2>&1 || skip "Slurm did not start: $(tail -n 1 "$work/start.log")"

model="$(sed -n '/^model:/,/^analyses:/p' "$root/studies/childs2007-simple-shaft.yaml" | sed '$d')"
cat > "$work/analytic.yaml" <<YAML
study: slurm-analytic
$model
analyses:
  analytic:
    max_frequency_hz: 50
sweep:
  grid:
    model.rotor.contact_location: {linspace: [0.5, 11.5, 200]}
    model.rotor.damping_ratio: {logspace: [0.001, 0.05, 100]}
YAML
cat > "$work/transient.yaml" <<YAML
study: slurm-transient
$model
analyses:
  analytic:
    max_frequency_hz: 50
  transient:
    speeds_rpm: [180, 360]
    duration_s: 2
    initial: {eccentricity: 1.0005, precession_hz: -5}
sweep:
  grid:
    model.rotor.contact_location: [6.02, 3.01]
    model.rotor.modes: [1, 3]
YAML

for study in analytic transient; do
  cd "$work"
  "$bin" run "$study.yaml" --db "single-$study.db" --quiet
  # A job folder with a blank, a quote, '#', '$(...)' and '%': sbatch must read
  # the quoted #SBATCH lines whole and bash must run none of it.
  jobs="$work/$study job's #\$(touch INJECTED) %a"
  out="$("$bin" submit "$study.yaml" --tasks 4 --dir "$jobs" --partition debug --time 30:00)"
  merge_job="$(sed -n 's/.*merge job \([0-9]*\).*/\1/p' <<<"$out")"
  [ -n "$merge_job" ] || { echo "slurm test: FAIL: submit printed no merge job: $out"; exit 1; }
  for _ in $(seq 1 600); do
    [ -z "$(squeue -h -j "$merge_job" 2>/dev/null)" ] && break
    sleep 0.2
  done
  state="$(scontrol show job "$merge_job" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')"
  [ "$state" = COMPLETED ] || { echo "slurm test: FAIL: $study merge job $merge_job ended $state"; cat "$jobs/logs/"*; exit 1; }
  [ -z "$(find "$work" -name INJECTED)" ] || { echo "slurm test: FAIL: a job script ran text of the job folder's name"; exit 1; }
  [ -e "$jobs/logs/shard-4.out" ] || { echo "slurm test: FAIL: no log $jobs/logs/shard-4.out"; ls -R "$jobs"; exit 1; }
  name="slurm-$study"
  if ! diff <("$root/scripts/dump-views" "single-$study.db") <("$root/scripts/dump-views" "$jobs/$name.db") >/dev/null; then
    echo "slurm test: FAIL: the merged $study database differs from the single-machine run"
    exit 1
  fi
  echo "slurm test: $study study, 4-task array + merge job: merged database equals the single-machine run"
done

#!/bin/sh
# usage: slurm_sweep_test.sh VINESIM SWEEP.yaml WORKDIR
# Runs a tiny sweep as a 2-task Slurm job array plus the merge job on a
# one-node cluster started here (munged, slurmctld, slurmd on localhost,
# all state in WORKDIR: scripts/slurm_sweep.sh --local-cluster, docs/batch.md),
# then checks that the merged tables equal a local --jobs 1 run. Exits 77
# (ctest SKIP_RETURN_CODE) when Slurm or munge is not installed, or when not
# root (the daemons run as root with SlurmUser=root).
set -u
vinesim=$1; sweep=$2; work=$3
for tool in munged munge unmunge slurmctld slurmd sbatch sinfo squeue scontrol scancel; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIP: '$tool' not found: install Debian's slurm-wlm and munge (scripts/install-deps.sh) to run this test"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then echo "SKIP: the one-node Slurm test starts daemons and must run as root"; exit 77; fi
script_dir=$(cd "$(dirname "$0")/../../scripts" && pwd)
exec sh "$script_dir/slurm_sweep.sh" --local-cluster "$work" "$vinesim" "$sweep" 2

#!/usr/bin/env bash
# One point of a planned bcisim sweep per array task (issue 18); the array index is the point's
# index in DIR/points.txt (plus BCISIM_POINT_OFFSET, 0 unless scripts/slurm/submit splits a sweep
# larger than the cluster's MaxArraySize into several arrays). scripts/slurm/submit plans the sweep,
# submits this script and the dependent collect job; by hand, after
# `bcisim sweep FILE ... --out DIR --plan`:
#   mkdir -p DIR/logs
#   BCISIM=/abs/bcisim BCISIM_SWEEP_DIR=/abs/DIR \
#     sbatch --array=0-$((N - 1))%K --output=/abs/DIR/logs/slurm-%A_%a.out scripts/slurm/sweep.sbatch
# The task runs `bcisim sweep --out DIR --point I -j 1`: a point already complete is skipped, so
# resubmitting the same array after a failure recomputes only what is missing or failed. Exit 0
# when the point is complete, 1 when it failed, 2 on bad input (the task is then FAILED and the
# collect job, --dependency=afterok, never runs).
# The environment comes from the submitting shell (sbatch's default --export=ALL): BCISIM,
# BCISIM_SWEEP_DIR and, when set, BCISIM_CACHE_DIR (the calibration cache; on a shared file
# system, written safely by many tasks at once). Paths must be absolute and visible from the
# compute nodes. Each point is single-threaded, hence one CPU per task.
# Memory: measured (/usr/bin/time -v, "Maximum resident set size"): 24 MB peak RSS per point of
# scenarios/rakshit2020_lambda_sweep.yaml (oracle decoders, 10 subjects x 10 trials, one
# `bcisim run`); 99 MB for a point with real decoders that calibrates its subjects itself
# (--set online.source=real, cache empty); 88 MB for `bcisim cache warm` of one subject. 256M
# leaves 2.5x headroom over the largest. Other scenarios may need more: override with
# `sbatch --mem=...` by hand, or SBATCH_MEM_PER_NODE=... in the environment of scripts/slurm/submit
# (environment variables override #SBATCH lines, command-line options override both).
#SBATCH --job-name=bcisim-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=256M
set -euo pipefail
: "${BCISIM_SWEEP_DIR:?sweep.sbatch: set BCISIM_SWEEP_DIR to the planned sweep directory (absolute)}"
: "${SLURM_ARRAY_TASK_ID:?sweep.sbatch: submit as a job array (sbatch --array=0-N)}"
point=$((${BCISIM_POINT_OFFSET:-0} + SLURM_ARRAY_TASK_ID))
echo "sweep.sbatch: point $point of $BCISIM_SWEEP_DIR on $(hostname) (job ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID})" >&2
exec "${BCISIM:-bcisim}" sweep --out "$BCISIM_SWEEP_DIR" --point "$point" -j 1

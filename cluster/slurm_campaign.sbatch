#!/bin/bash
# A campaign's trials as a Slurm job array: array task i runs line i+1 of the jobs file that
# `loong campaign jobs` printed (each line one `loong sim --trial-index` job writing its result
# atomically into the campaign's folder, which must be on a file system every node sees).
#
#   loong campaign jobs FILE --out DIR > DIR/jobs.txt        # (--missing: only trials without result)
#   sbatch --array=0-$(( $(wc -l < DIR/jobs.txt) - 1 )) cluster/slurm_campaign.sbatch DIR/jobs.txt
#   loong campaign merge DIR                                  # after the array finished
#
# `--loong PATH` of `campaign jobs` names the executable as the nodes see it. One CPU per trial:
# a trial is single-threaded (frontend.mapping_thread: true would use a second).
#SBATCH --job-name=loong-campaign
#SBATCH --cpus-per-task=1
#SBATCH --output=loong-campaign-%A_%a.out
set -euo pipefail
jobs=${1:?usage: sbatch --array=0-N cluster/slurm_campaign.sbatch JOBS_FILE}
i=${SLURM_ARRAY_TASK_ID:?not a job array task (sbatch --array=0-N)}
line=$(sed -n "$((i + 1))p" "$jobs")
if [ -z "$line" ]; then
  echo "no job $i in $jobs" >&2
  exit 1
fi
echo "loong campaign job $i on $(hostname): $line"
exec bash -c "$line"

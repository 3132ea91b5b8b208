#!/usr/bin/env bash
# One `towr-cli solve` per Slurm array task (docs/batch-and-golden.md).
#
# LIST is a text file with one problem path per line; task i solves line i+1 into
# OUT_DIR/<problem file stem>/ (solve.log holds its report). Submit and merge:
#   n=$(wc -l < problems.txt)
#   job=$(sbatch --parsable --array=0-$((n - 1)) docs/recipes/slurm_array.sbatch problems.txt results/sweep)
#   sbatch --dependency=afterany:${job} --wrap "towr-cli batch --merge results/sweep -o results/sweep"
# (add %K to --array to run at most K tasks at a time). TOWR_CLI: the binary (default towr-cli).
#SBATCH --job-name=towr-cli
#SBATCH --cpus-per-task=1
#SBATCH --time=00:15:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
list="$1"
out="$2"
problem="$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "${list}")"
if [[ -z "${problem}" ]]; then
  echo "error: ${list} has no line $((SLURM_ARRAY_TASK_ID + 1))" >&2
  exit 2
fi
name="$(basename "${problem}" .yaml)"
mkdir -p "${out}/${name}"
# One core per task: the solve is single-threaded (serial OpenBLAS).
exec "${TOWR_CLI:-towr-cli}" solve "${problem}" -o "${out}/${name}" --no-render \
  > "${out}/${name}/solve.log" 2>&1

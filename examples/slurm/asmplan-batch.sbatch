#!/bin/bash
# One share of an asmplan batch, as one task of a Slurm job array: task K of
# an array of N takes every N-th product of LIST from the K-th, and appends
# its records to DIR/results.jsonl, which every task shares (docs/batch.md).
#
#   sbatch --array=1-8 examples/slurm/asmplan-batch.sbatch LIST DIR
#
# The array's indices must be one contiguous range (1-8, or 0-7; a limit of
# tasks at once, 1-8%4, is fine; a step, 1-8:2, is not). examples/slurm/submit
# submits the array and, after it, the job that writes the summary. A task
# that was cut short (time limit, preemption) loses only the product in
# flight: run the array again and it goes on from the records.
#SBATCH --job-name=asmplan-batch
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=04:00:00
#SBATCH --output=asmplan-batch-%A_%a.out
set -euo pipefail

list=${1:?usage: sbatch --array=1-N asmplan-batch.sbatch LIST DIR}
out=${2:?usage: sbatch --array=1-N asmplan-batch.sbatch LIST DIR}
asmplan=${ASMPLAN:-asmplan}  # the binary: set ASMPLAN=/path/to/build/bin/asmplan if it is not on the PATH

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "asmplan-batch.sbatch: not an array task: submit it with sbatch --array=1-N" >&2
  exit 2
fi
k=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1))
n=$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))

# The task's own cores and memory, not the node's: the graph may take 3/4 of
# the memory Slurm gave the task.
export ASMPLAN_THREADS=${SLURM_CPUS_PER_TASK:-1}
memory=()
if [ -n "${SLURM_MEM_PER_NODE:-}" ]; then
  memory=(--max-memory "$((SLURM_MEM_PER_NODE * 3 / 4))M")
fi

exec "$asmplan" batch "$list" --out "$out" --share "$k/$n" --no-summary "${memory[@]}"

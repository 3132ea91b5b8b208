#!/usr/bin/env bash
# Fans a problem set out over ssh hosts with GNU Parallel, one `towr-cli solve` per problem,
# then joins the results with `towr-cli batch --merge` (docs/batch-and-golden.md).
#
# Usage: docs/recipes/parallel_ssh.sh OUT_DIR PROBLEM.yaml...
# Environment:
#   HOSTS     GNU Parallel --sshlogin list, e.g. "4/alice@node1,4/node2" (N/ = jobs on that
#             host); default ":" = this machine only (no ssh)
#   TOWR_CLI  the towr-cli binary on every host (default: towr-cli on PATH)
#   JOBS      jobs per host when HOSTS does not say (default: one per CPU core)
# The hosts share the file system (NFS, the same path): every job runs in this directory and
# writes OUT_DIR/<problem file stem>/ (solve.log holds its report). Exit code: the merge's
# (0 only when every problem converged and passed verify).
set -euo pipefail
if (($# < 2)); then
  echo "usage: $0 OUT_DIR PROBLEM.yaml..." >&2
  exit 2
fi
out="$1"
shift
cli="${TOWR_CLI:-towr-cli}"
mkdir -p "${out}"
# One job per problem; a failing job does not stop the others (the merge reports it).
parallel --will-cite --sshlogin "${HOSTS:-:}" --jobs "${JOBS:-100%}" --workdir "${PWD}" \
  "mkdir -p ${out}/{/.} && ${cli} solve {} -o ${out}/{/.} --no-render > ${out}/{/.}/solve.log 2>&1" \
  ::: "$@" || true
exec "${cli}" batch --merge "${out}" -o "${out}"

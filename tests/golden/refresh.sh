#!/usr/bin/env bash
# Deliberately refreshes the goldens of tests/golden/ (docs/batch-and-golden.md).
# Usage: tests/golden/refresh.sh [path/to/towr-cli] [NAME...]
#   default binary: build/towr-cli; default names: every directory already in tests/golden/.
# Solves each problems/NAME.yaml with `towr-cli batch -j 2` under the pinned OpenBLAS kernel
# (OPENBLAS_CORETYPE, default Nehalem: the same one the golden ctest uses), refuses to store a
# result that did not converge, and copies trajectory.csv, phases.csv, summary.json and
# problem.yaml into tests/golden/NAME/. Review the change with `git diff --stat tests/golden`
# and say in the commit message why the goldens moved.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cli="${1:-${root}/build/towr-cli}"
shift || true
if [[ ! -x "${cli}" ]]; then
  echo "error: ${cli}: no towr-cli binary (build first, or pass its path)" >&2
  exit 2
fi
names=("$@")
if ((${#names[@]} == 0)); then
  for d in "${root}"/tests/golden/*/; do names+=("$(basename "${d}")"); done
fi
problems=()
for n in "${names[@]}"; do
  [[ -f "${root}/problems/${n}.yaml" ]] || { echo "error: problems/${n}.yaml: no such problem" >&2; exit 2; }
  problems+=("${root}/problems/${n}.yaml")
done
export OPENBLAS_CORETYPE="${OPENBLAS_CORETYPE:-Nehalem}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
"${cli}" batch "${problems[@]}" -j 2 -o "${work}" -q || true
for n in "${names[@]}"; do
  if ! grep -q '"converged": true' "${work}/${n}/summary.json" 2>/dev/null; then
    echo "error: ${n} did not converge; goldens left unchanged" >&2
    cat "${work}/summary.md" >&2
    exit 1
  fi
  if ! grep -q '"passed": true' "${work}/${n}/summary.json"; then
    echo "note: ${n} converged but fails verify (stored as it is; compare checks the verdict)" >&2
  fi
done
for n in "${names[@]}"; do
  mkdir -p "${root}/tests/golden/${n}"
  for f in trajectory.csv phases.csv summary.json problem.yaml; do
    cp "${work}/${n}/${f}" "${root}/tests/golden/${n}/${f}"
  done
  echo "refreshed tests/golden/${n}"
done

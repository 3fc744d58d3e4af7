#!/usr/bin/env bash
# Run the test suite; pytest's exit code 5 (no tests collected) counts as a failure.
set -uo pipefail
PY=${1:-python}
"$PY" -m pytest -q "${@:2}"
rc=$?
if [ $rc -eq 5 ]; then
  echo "run_tests: pytest collected no tests: failing" >&2
  exit 1
fi
exit $rc

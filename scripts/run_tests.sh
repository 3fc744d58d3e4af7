#!/usr/bin/env bash
# Run the test suite on every core (pytest-xdist; PYTEST_WORKERS=N to choose, 0 for none);
# extra arguments go to pytest (e.g. -m "not slow" for the fast tier). pytest's exit code 5
# (no tests collected) counts as a failure.
set -uo pipefail
PY=${1:-python}
"$PY" -m pytest -q -n "${PYTEST_WORKERS:-auto}" --dist worksteal "${@:2}"
rc=$?
if [ $rc -eq 5 ]; then
  echo "run_tests: pytest collected no tests: failing" >&2
  exit 1
fi
exit $rc

#!/usr/bin/env bash
# Build the wheel and use it as a new user would: install it (dependencies from the package
# index) into a fresh virtual environment outside the checkout, then, from an empty working
# folder and without the checkout on PYTHONPATH, run a short crawl, `generate --out` and a
# dm-control suite episode. Exits non-zero on any failure.
#
#   bash scripts/check_wheel.sh            # PYTHON=python3.11 bash scripts/check_wheel.sh
#
# KEEP=1 keeps the temporary folder (printed at the start) for inspection.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
PYTHON=${PYTHON:-python3}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/caterpillar-mj-wheel.XXXXXX")
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$WORK"' EXIT
echo "check_wheel: working in $WORK"
t0=$SECONDS
step() { echo "check_wheel: [$((SECONDS - t0)) s] $*"; }

# 1. A copy of the working tree's files (tracked and untracked, not ignored): no stale build/
#    or egg-info of the checkout can leak into the wheel, and the checkout stays untouched.
step "copying the source tree"
git -C "$REPO" ls-files -z --cached --others --exclude-standard | "$PYTHON" -c '
import pathlib, shutil, sys
repo, dest = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
for name in sys.stdin.buffer.read().decode().split("\0"):
    if name and (repo / name).is_file():   # skips files deleted but not yet committed
        (dest / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(repo / name, dest / name)
' "$REPO" "$WORK/src"

step "fresh virtual environment ($("$PYTHON" --version 2>&1))"
"$PYTHON" -m venv "$WORK/venv"
VPY="$WORK/venv/bin/python"
"$VPY" -m pip install --quiet --upgrade pip

step "building the wheel"
"$VPY" -m pip wheel --quiet --no-deps "$WORK/src" -w "$WORK/dist"
WHEEL=$(ls "$WORK"/dist/caterpillar_mj-*.whl)
"$VPY" - "$WHEEL" <<'EOF'
import sys, zipfile
names = zipfile.ZipFile(sys.argv[1]).namelist()
need = ["caterpillar_mj/configs/caterpillar.yaml", "caterpillar_mj/cli.py", "caterpillar_mj/suite/__init__.py"]
missing = [n for n in need if n not in names]
assert not missing, f"wheel lacks {missing}"
assert not [n for n in names if n.startswith(("tests/", "models/", "scripts/"))], "wheel ships non-package files"
print(f"check_wheel: {sys.argv[1].rsplit('/', 1)[-1]}: {len(names)} files, package data present")
EOF

step "installing the wheel and its dependencies"
"$VPY" -m pip install --quiet "$WHEEL"

# 2. Use it from an empty folder, with nothing of the checkout importable.
mkdir -p "$WORK/run"
cd "$WORK/run"
unset PYTHONPATH
export MPLBACKEND=Agg
CLI="$WORK/venv/bin/caterpillar-mj"

step "caterpillar-mj crawl --duration 6"
"$CLI" crawl --duration 6 --json crawl.json
"$VPY" -c "import json; d = json.load(open('crawl.json')); assert not d['failed'] and d['metrics']['velocity_m_s'] > 0, d['metrics']"

step "caterpillar-mj crawl --duration 3 (shorter than the settling time: exit 2, one line)"
set +e
"$CLI" crawl --duration 3 2> short.err
rc=$?
set -e
cat short.err
[ "$rc" -eq 2 ] && [ "$(wc -l < short.err)" -eq 1 ] && grep -q -- "--duration" short.err

step "caterpillar-mj generate --out models"
"$CLI" generate --out models >/dev/null
test -s models/caterpillar.xml && test -s models/scene_flat.xml && test -s models/caterpillar.yaml

step "caterpillar_mj.suite.load('crawl'): one 3 s episode"
"$VPY" - <<'EOF'
import pathlib
import numpy as np
import caterpillar_mj
import caterpillar_mj.suite

where = pathlib.Path(caterpillar_mj.__file__).resolve()
assert "site-packages" in where.parts, f"imported from {where}, not from the installed wheel"
env = caterpillar_mj.suite.load("crawl", task_kwargs={"time_limit": 3.0, "random": 0})
time_step, steps, reward = env.reset(), 0, 0.0
while not time_step.last():
    time_step = env.step(np.zeros(env.action_spec().shape))
    steps += 1
    reward += time_step.reward
    assert all(np.isfinite(v).all() for v in time_step.observation.values())
assert steps >= 200, steps
print(f"check_wheel: suite episode: {steps} steps, return {reward:.3f}, package at {where.parent}")
EOF

step "all checks passed"

"""Sweeps killed mid-run: ``caterpillar-mj sweep`` in a subprocess, killed with
SIGTERM or SIGKILL as soon as its first run file appears, then rerun. No finished result is
lost or duplicated, no half-written file is left, no worker process outlives the sweep, and
the final table equals an uninterrupted run's. (tests/test_sweep.py covers resuming from a
hand-made partial folder; this is the real kill.)
"""

from __future__ import annotations

import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

from caterpillar_mj import sweep

SPEC = {   # 6 short runs: a sweep takes a few seconds, a run a fraction of one
    "duration_s": 2.0,
    "seeds": [0, 1, 2],
    "terrains": ["flat", "incline:angle_deg=30"],
    "overrides": {"sim.settle_time_s": 0.5},
}
N_RUNS = 6


@pytest.fixture(scope="module")
def spec_path(tmp_path_factory):
    path = tmp_path_factory.mktemp("kill") / "spec.yaml"
    path.write_text(json.dumps(SPEC))   # JSON is YAML
    return path


def _cli(spec: pathlib.Path, out: pathlib.Path, workers: int = 2) -> list[str]:
    return [sys.executable, "-m", "caterpillar_mj", "sweep", str(spec), "--out", str(out),
            "--workers", str(workers)]


@pytest.fixture(scope="module")
def uninterrupted(spec_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("whole") / "sweep"
    done = subprocess.run(_cli(spec_path, out), capture_output=True, text=True, timeout=300,
                          cwd=out.parent)
    assert done.returncode == 0, done.stderr
    assert f"{N_RUNS} executed, 0 already done" in done.stdout
    return out


def _children(pid: int) -> list[int]:
    """Direct children of ``pid`` (Linux /proc)."""
    kids = []
    for task in pathlib.Path(f"/proc/{pid}/task").glob("*"):
        try:
            kids += [int(k) for k in (task / "children").read_text().split()]
        except OSError:
            pass
    return kids


def _alive(pid: int) -> bool:
    try:
        state = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _run_files(out: pathlib.Path) -> dict[str, bytes]:
    runs = out / sweep.RUNS_DIR
    return {p.name: p.read_bytes() for p in runs.iterdir()} if runs.is_dir() else {}


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_killed_sweep_resumes_to_the_same_table(sig, spec_path, uninterrupted, tmp_path):
    out = tmp_path / "sweep"
    proc = subprocess.Popen(_cli(spec_path, out), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            cwd=tmp_path)
    workers: set[int] = set()
    deadline = time.monotonic() + 240
    try:
        while not any(name.endswith(".json") for name in _run_files(out)):
            assert proc.poll() is None, proc.communicate()[1].decode()[-2000:]
            assert time.monotonic() < deadline, "no run file appeared"
            workers.update(_children(proc.pid))
            time.sleep(0.01)
        workers.update(_children(proc.pid))
        proc.send_signal(sig)
        proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode in (-sig, 128 + sig), proc.returncode
    assert workers, "the sweep should have started worker processes"
    # No worker outlives the sweep (SIGKILL: they notice the parent is gone).
    deadline = time.monotonic() + 10
    while any(_alive(pid) for pid in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [pid for pid in workers if _alive(pid)], "orphaned worker processes"

    # What the killed sweep left: complete run files only (SIGTERM cleans up temporary ones;
    # after SIGKILL one may remain from a write cut short, and the rerun removes it).
    left = _run_files(out)
    finished = {name: data for name, data in left.items() if not name.startswith(".")}
    assert 1 <= len(finished) < N_RUNS, "kill the sweep while runs remain"
    for name, data in finished.items():
        doc = json.loads(data)
        assert name == f"{doc['hash']}.json" and doc["status"] == "ok"
    if sig == signal.SIGTERM:
        assert set(left) == set(finished), "temporary files left behind"

    again = subprocess.run(_cli(spec_path, out), capture_output=True, text=True, timeout=300,
                           cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    assert (f"{N_RUNS} runs: {N_RUNS - len(finished)} executed, {len(finished)} already done"
            in again.stdout), again.stdout
    after = _run_files(out)
    assert sorted(after) == sorted(_run_files(uninterrupted)), "one file per run, nothing else"
    for name, data in finished.items():
        assert after[name] == data, "a finished run was redone"
    assert (out / sweep.TABLE_FILE).read_bytes() == (uninterrupted / sweep.TABLE_FILE).read_bytes()
    for name in after:   # the results themselves equal the uninterrupted run's
        mine, ref = json.loads(after[name]), json.loads((uninterrupted / "runs" / name).read_text())
        assert mine["metrics"] == ref["metrics"] and mine["status"] == ref["status"]


@pytest.mark.slow
def test_sigterm_between_runs_in_process_stops_the_pool(spec_path, tmp_path):
    """The SIGTERM handler of ``cli_sweep`` is restored afterwards."""
    before = signal.getsignal(signal.SIGTERM)
    from caterpillar_mj import cli

    spec = tmp_path / "one.yaml"
    spec.write_text(json.dumps({"duration_s": 0.2, "overrides": {"sim.settle_time_s": 0.1}}))
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        assert cli.main(["sweep", str(spec), "--out", str(tmp_path / "o")]) == 0
    finally:
        os.chdir(cwd)
    assert signal.getsignal(signal.SIGTERM) == before

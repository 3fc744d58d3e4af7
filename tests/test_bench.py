"""Smoke test of the benchmark: tiny repeat counts, no timing assertions."""

import json

import caterpillar_mj as cm
from caterpillar_mj.bench import format_table, run_bench


def test_bench_runs_and_reports_ratios():
    # settling shortened so that the 0.1 s memory crawl is long enough to be measured
    res = run_bench(cm.load_config(overrides={"sim.settle_time_s": 0.05}), repeats=1, crawl_s=0.2, reference_s=0.05,
                    sweep_repeats=0, memory_crawl_s=0.1)
    for key in ("crawl_callback", "bare", "crawl_native", "bare_native", "reference",
                "suite_hierarchy", "suite_direct"):
        assert res["rtf"][key] > 0
    assert set(res["ratios"]) >= {"overhead_callback", "native_vs_bare",
                                  "suite_hierarchy_vs_crawl", "suite_direct_vs_crawl"}
    assert res["peak_memory_mib"]["callback"] > 10
    table = format_table(res)
    assert "controller overhead" in table and "swimmer6" in table and "suite `crawl`" in table
    assert res["batch"]["batch_vs_bare"] > 0 and 0 < res["vector_env"]["async_vs_batched"]
    # the run's own engine time (BatchCore.engine_wall_s) is part of its wall time, not all
    assert 0 < res["batch"]["controller_share"] < 1
    assert 0 < res["batch_manduca"]["controller_share"] < 1 and "Manduca" in table
    assert "BatchSimulation" in table and "vector env" in table
    json.dumps(res)   # the --json output is plain JSON

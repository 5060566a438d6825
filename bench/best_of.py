#!/usr/bin/python3
"""Runs build/bin/railweld-bench with repetitions and prints, per benchmark, the best
(highest) element_updates_per_s with the spread over the repetitions (benchmarks
without that counter are skipped; pass --benchmark_filter=... to choose).
Usage: bench/best_of.py [repetitions] [extra railweld-bench arguments...]"""
import json
import subprocess
import sys

reps = int(sys.argv[1]) if len(sys.argv) > 1 else 5
cmd = ["build/bin/railweld-bench", f"--benchmark_repetitions={reps}", "--benchmark_format=json",
       "--benchmark_min_time=0.5"] + sys.argv[2:]
out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
runs = {}
for b in out["benchmarks"]:
    if b.get("run_type") == "iteration" and "element_updates_per_s" in b:
        runs.setdefault(b["run_name"], []).append(b)
for name, rs in runs.items():
    rates = sorted(r["element_updates_per_s"] for r in rs)
    best = max(rs, key=lambda r: r["element_updates_per_s"])
    print(f"{name:36s} best {rates[-1] / 1e6:6.2f} M/s  (min {rates[0] / 1e6:6.2f}, median "
          f"{rates[len(rates) // 2] / 1e6:6.2f}, n={len(rates)})  {best['bytes_per_update']:.0f} B/update  "
          f"{best['real_time']:.1f} ms/step")

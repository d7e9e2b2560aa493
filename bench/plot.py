#!/usr/bin/python3
"""plot.py -- draws the lookup-table tradeoff from tmk_bench's output: time and error vs table size.

Run with Debian's /usr/bin/python3 (python3-matplotlib):
    /usr/bin/python3 bench/plot.py --bench bench.json --report report.json -o tradeoff.png
--bench is google-benchmark's JSON (--benchmark_out), --report the harness's (--report_out).
"""
import argparse
import json
import re
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

ROW = re.compile(r"^(direct|table)/(\w+)/catmull_rom/(?:e:(\d+)/)?n:(\d+)$")
ISA_ORDER = ["scalar", "sse2", "avx2", "avx512", "neon"]


def load_times(path):
    """{(strategy, isa, entries, n): median ns per sample} over every repetition in the file."""
    with open(path) as f:
        bench = json.load(f)
    runs = {}
    for b in bench["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration" or b.get("error_occurred"):
            continue
        m = ROW.match(b.get("run_name", b["name"]))
        if not m or "ns_per_sample" not in b:
            continue
        strategy, isa, entries, n = m.group(1), m.group(2), m.group(3), int(m.group(4))
        key = (strategy, isa, int(entries) if entries else None, n)
        runs.setdefault(key, []).append(b["ns_per_sample"])
    return {k: statistics.median(v) for k, v in runs.items()}


def size_str(nbytes):
    for unit in ("KiB", "MiB", "GiB"):
        nbytes /= 1024
        if nbytes < 1024 or unit == "GiB":
            return f"{nbytes:.0f} {unit}"


def time_panel(ax, times, n):
    isas = sorted({k[1] for k in times if k[3] == n}, key=ISA_ORDER.index)
    for i, isa in enumerate(isas):
        color = f"C{i}"
        pts = sorted((k[2], v) for k, v in times.items() if k[0] == "table" and k[1] == isa and k[3] == n)
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=color, label=f"table, {isa}")
        direct = times.get(("direct", isa, None, n))
        if direct is not None:
            ax.axhline(direct, color=color, linestyle="--", label=f"direct, {isa}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("table entries")
    ax.set_ylabel("ns per sample (lower is faster)")
    ax.set_title(f"time, n = {n} ({size_str(24 * n)} of arrays)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)


def error_panel(ax, report):
    acc = report["accuracy"]
    rows = sorted(acc["table"], key=lambda r: r["entries"])
    entries = [r["entries"] for r in rows]
    ax.plot(entries, [r["max_rel"] for r in rows], "o-", color="C3", label="table, measured max |err| / sum|k|")
    ax.plot(entries, [r["bound"] for r in rows], "s:", color="C7", label="table, bound E (tmk_lut_weight_error)")
    ax.axhline(acc["direct"]["max_rel"], color="C0", linestyle="--", label="direct, measured max |err| / sum|k|")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("table entries")
    ax.set_ylabel("error relative to sum |k_j|")
    ax.set_title(f"error, {acc['samples']} t in [0,1], worst over ISAs")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", required=True, help="google-benchmark JSON (--benchmark_out)")
    ap.add_argument("--report", required=True, help="tmk_bench --report_out JSON")
    ap.add_argument("-o", "--out", required=True, help="PNG to write")
    args = ap.parse_args()

    times = load_times(args.bench)
    with open(args.report) as f:
        report = json.load(f)
    sizes = sorted({k[3] for k in times if k[0] == "table"})
    # The smallest n shows the cache-resident cost, the largest the memory-bound one.
    shown = sorted({sizes[0], sizes[-1]}) if sizes else []
    fig, axes = plt.subplots(1, len(shown) + 1, figsize=(6 * (len(shown) + 1), 5), squeeze=False)
    for ax, n in zip(axes[0], shown):
        time_panel(ax, times, n)
    error_panel(axes[0][-1], report)
    fig.suptitle(f"tmk: precomputed t*M table vs direct evaluation, Catmull-Rom -- {report['cpu']}, {report['date']}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Turns Google Benchmark JSON into the project's table and last-line JSON figures.

Usage: bench_summary.py SUITE BENCH.json
"""
import json
import sys


def medians(path):
    data = json.load(open(path))
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        name = b.get("run_name", b["name"])
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
        out[name] = b["real_time"] * scale  # microseconds
    return out


def rfid(m):
    fast, naive = m["BM_Update/0"], m["BM_NaiveUpdate/0"]
    table, naive_table = m["BM_Update/1"], m["BM_NaiveUpdate/1"]
    second_simplified, second_table = m["BM_TrackerSecond/0"], m["BM_TrackerSecond/1"]
    rows = [
        ("update, simplified model (100 x 100)", fast, "us"),
        ("naive update, simplified model", naive, "us"),
        ("update, table model (100 x 100)", table, "us"),
        ("naive update, table model", naive_table, "us"),
        ("200 tags, 1 s at 10 Hz, simplified", second_simplified / 1e3, "ms"),
        ("200 tags, 1 s at 10 Hz, table", second_table / 1e3, "ms"),
    ]
    print("\n%-42s %12s" % ("benchmark (median, one core)", "time"))
    for name, value, unit in rows:
        print("%-42s %9.2f %s" % (name, value, unit))
    figures = {
        "update_us": round(fast, 2),
        "naive_update_us": round(naive, 2),
        "speedup_vs_naive": round(naive / fast, 1),
        "table_update_us": round(table, 2),
        "table_speedup_vs_naive": round(naive_table / table, 1),
        # One second of operation costs this many microseconds: percent of one core.
        "cpu_200_tags_10hz_pct": round(100.0 * second_simplified / 1e6, 2),
        "cpu_200_tags_10hz_table_pct": round(100.0 * second_table / 1e6, 2),
    }
    print(json.dumps(figures))


if __name__ == "__main__":
    {"rfid": rfid}[sys.argv[1]](medians(sys.argv[2]))

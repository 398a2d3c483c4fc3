#!/usr/bin/python3
"""Prints the figures of one metrics.json (docs/metrics.md) as a few readable lines.

Usage: summarize_metrics.py METRICS_JSON
"""
import json
import sys


def fmt(value, spec):
    return "n/a" if value is None else format(value, spec)


def main():
    m = json.load(open(sys.argv[1]))
    run, tags, odo, clr, goal = m["run"], m["tags"]["summary"], m["odometry"], m["clearance"], m["goal"]
    print("== figures of the run (%s, seed %s; all in %s)" % (m["world"], m.get("seed"), sys.argv[1]))
    print("simulated %.1f s in %.1f s of wall time: real-time factor %.2f"
          % (run["sim_duration_s"], run["wall_duration_s"], run["real_time_factor"]))
    for kind in ("landmark", "obstacle", "person"):
        s = tags.get(kind)
        if s and s["tags"]:
            print("RFID %-9s tags: %2d estimated, median error %s m (p90 %s m), median 90%% area %s m^2"
                  % (kind, s["tags"], fmt(s["median_error_m"], ".3f"), fmt(s["p90_error_m"], ".3f"),
                     fmt(s["median_area90_m2"], ".3f")))
    print("odometry: %.2f m driven, final drift %.3f m, heading drift %.1f deg"
          % (odo["distance_travelled_m"], odo["final_drift_m"], odo["final_heading_drift_deg"]))
    against = clr.get("min_against") or {}
    print("clearance: minimum %s m (against %s %s); collisions %d (the robot drove into something),"
          " struck by people %d (a walker reached a robot that stood or moved away)"
          % (fmt(clr["min_clearance_m"], ".3f"), against.get("type", "-"), against.get("id", "-"),
             clr["collisions"], clr.get("struck_by_people", 0)))
    for c in clr.get("contacts", []):
        print("  contact at %.1f s with %s %s (%s): robot %.2f m/s (%.2f towards it), %s; navigator: %s"
              % (c["t_s"], c["type"], c["id"], "struck" if c["struck"] else "collision",
                 c["robot_linear_mps"], c["approach_mps"] or 0.0,
                 "avoiding it as R = %.2f m" % c["known_radius_m"] if c["known"] else "not among what it avoided",
                 c["navigator_state"] or "-"))
    if goal["set"]:
        print("goal (%.2f, %.2f): %s, final distance %s m"
              % (goal["x_m"], goal["y_m"], "reached" if goal["reached"] else "NOT reached",
                 fmt(goal["final_distance_m"], ".3f")))
    for name, s in m["stages"].items():
        print("stage %-14s %5d messages, %6.2f Hz, latency mean %s ms (p95 %s ms)"
              % (name, s["count"], s["rate_hz"] or 0.0, fmt(s["latency_mean_ms"], ".1f"),
                 fmt(s["latency_p95_ms"], ".1f")))


if __name__ == "__main__":
    main()

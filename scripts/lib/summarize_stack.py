#!/usr/bin/python3
"""The figures of `scripts/eval stack`: one run of sim.launch per seed, each in DIR/seedN/
(DIR/seedN_runK/ when a seed runs several times): metrics.json of the evaluator,
go_to_node.log of the action client, rtf_rejected of a run that fell behind every time.

Usage: summarize_stack.py DIR WORLD GOAL RATE RUN...   (RUN: N, or N.K for run K of seed N)
Prints one line per seed, then, as its last line, one JSON object of figures.
       summarize_stack.py --kept-up METRICS_JSON RATE BASE_DRIVER_YAML
Exits 0 when the run kept up with real time x RATE, else prints why and exits 1.
"""
import json
import os
import statistics
import sys


def median(values):
    values = [v for v in values if v is not None]
    return round(statistics.median(values), 4) if values else None


def mean(values):
    values = [v for v in values if v is not None]
    return round(statistics.mean(values), 4) if values else None


def result_of(log_path):
    """The go_to_node client's last line: "SUCCEEDED: arrived (last node F)", or why not."""
    try:
        lines = [l.strip() for l in open(log_path) if l.strip()]
    except OSError:
        return "no go_to_node.log"
    return lines[-1] if lines else "empty go_to_node.log"


def kept_up(metrics_path, rate, base_driver_yaml):
    """Why the run fell behind, or "" when it kept up. The simulator's clock holds its pace
    while the nodes starve, so its real-time factor alone does not tell: the base driver's loop
    runs on the wall clock, and its odometry rate per wall second falls when the machine cannot
    keep up with the whole stack."""
    import yaml
    control_hz = float(yaml.safe_load(open(base_driver_yaml))["control_rate_hz"])
    try:
        m = json.load(open(metrics_path))
    except (OSError, ValueError) as e:
        return "no metrics: %s" % e
    rtf = m["run"]["real_time_factor"] or 0.0
    if rtf < 0.9 * rate:
        return "the simulation ran at %.2f x real time, not %.2f" % (rtf, rate)
    odom_hz = (m["stages"]["odom"]["rate_hz"] or 0.0) * rate
    # A loop a few periods late in a second is what a busy computer does on the robot too;
    # below 0.8 of its rate the machine is short of CPU for the whole stack.
    if odom_hz < 0.8 * control_hz:
        return ("the base driver's loop ran at %.1f Hz of wall time, not %.0f Hz"
                % (odom_hz, control_hz))
    return ""


def main():
    if sys.argv[1] == "--kept-up":
        why = kept_up(sys.argv[2], float(sys.argv[3]), sys.argv[4])
        if why:
            print(why)
        sys.exit(1 if why else 0)
    out_dir, world, goal, rate = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    labels = sys.argv[5:]
    runs, rejected = [], []
    for label in labels:
        seed = int(label.split(".")[0])
        name = "seed%d" % seed if "." not in label else "seed%d_run%s" % (seed, label.split(".")[1])
        d = os.path.join(out_dir, name)
        if os.path.exists(os.path.join(d, "rtf_rejected")):
            rejected.append(label)
            print("seed %5s: rejected, the run fell behind real time x %.2f: %s"
                  % (label, rate, open(os.path.join(d, "rtf_rejected")).read().strip()))
            continue
        try:
            m = json.load(open(os.path.join(d, "metrics.json")))
        except (OSError, ValueError) as e:
            runs.append({"seed": seed, "arrived": False, "action": "no metrics: %s" % e,
                         "time_s": None, "collisions": 0, "struck_by_people": 0,
                         "min_gap_m": None, "loc_mean_error_m": None, "real_time_factor": None,
                         "contacts": []})
            print("seed %5s: FAILED  the run left no metrics (%s); see %s.log" % (label, e, d))
            continue
        action = result_of(os.path.join(d, "go_to_node.log"))
        clr, goal_m = m["clearance"], m["goal"]
        arrived = action.startswith("SUCCEEDED") and bool(goal_m["reached"])
        against = clr["min_against"] or {}
        run = {"seed": seed, "arrived": arrived, "action": action,
               "time_s": goal_m["reached_t_s"] if arrived else None,
               "collisions": clr["collisions"], "struck_by_people": clr.get("struck_by_people", 0),
               "min_gap_m": clr["min_clearance_m"],
               "min_gap_to": "%s %s" % (against.get("type"), against.get("id")),
               "loc_mean_error_m": m["localization"]["summary"]["mean_error_m"],
               "real_time_factor": m["run"]["real_time_factor"],
               "contacts": clr.get("contacts", [])}
        runs.append(run)
        print("seed %5s: %-7s %s; collisions %d, struck %d, least gap %s m (%s), loc error %s m, "
              "time %s s, real-time factor %.2f"
              % (label, "arrived" if arrived else "FAILED", action, run["collisions"],
                 run["struck_by_people"], run["min_gap_m"], run["min_gap_to"],
                 run["loc_mean_error_m"], run["time_s"], run["real_time_factor"] or 0.0))
        for c in run["contacts"]:
            print("          contact at %.1f s with %s %s (%s): robot %.2f m/s, %.2f towards it; "
                  "person velocity (%.2f, %.2f) m/s; navigator %s, %s"
                  % (c["t_s"], c["type"], c["id"], "struck" if c["struck"] else "collision",
                     c["robot_linear_mps"], c["approach_mps"] or 0.0, c["thing_vx_mps"] or 0.0,
                     c["thing_vy_mps"] or 0.0,
                     "avoided it as R = %.2f m" % c["known_radius_m"] if c["known"]
                     else "did not have it among what it avoided", c["navigator_state"] or "-"))
    gaps = [r["min_gap_m"] for r in runs if r["min_gap_m"] is not None]
    n = len(runs)
    print(json.dumps({
        "suite": "stack", "world": world, "goal": goal, "rate": rate,
        "seeds": len(set(l.split(".")[0] for l in labels)), "runs": n, "rejected_runs": rejected,
        "success_rate": round(sum(r["arrived"] for r in runs) / n, 4) if n else None,
        "collisions": sum(r["collisions"] for r in runs),
        "struck_by_people": sum(r["struck_by_people"] for r in runs),
        "min_gap_m": min(gaps) if gaps else None,
        "median_min_gap_m": median(gaps),
        "runs_below_0_05_m": sum(g < 0.05 for g in gaps),
        "median_time_s": median([r["time_s"] for r in runs]),
        "loc_mean_error_m": mean([r["loc_mean_error_m"] for r in runs]),
        "median_real_time_factor": median([r["real_time_factor"] for r in runs])}))


if __name__ == "__main__":
    main()

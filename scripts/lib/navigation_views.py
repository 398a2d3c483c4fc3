#!/usr/bin/python3
"""What the robot saw of the visitor, from the decisions_<seed>.csv of eval_navigation --out-dir
(one row per planning tick: the truth of the robot and the people, the decision, the circles
avoided). For each DIR, over all its seeds:

- moving ticks (faster than 0.05 m/s, in the main corridor) whose heading is more than the
  camera's half view (21.5 deg) off the corridor's direction (+x);
- ticks with the visitor 1.5-6 m ahead (x beyond the robot's) and outside the camera's view;
- ticks avoiding a track of the visitor's tag (or its "/other" track) whose centre is more than
  2 m from where the visitor truly is, of all ticks avoiding such a track.

usage: scripts/lib/navigation_views.py DIR [DIR ...]
"""
import csv
import glob
import math
import sys

HALF_VIEW_RAD = math.radians(21.5)  # the 43 deg camera (launch/config/simulator.yaml)
VISITOR_TAG = "30000001"            # maps/corridor.world.yaml


def views(directory):
    moving = off_axis = ahead = unseen = tracked = stale = 0
    files = glob.glob(directory + "/decisions_*.csv")
    if not files:
        sys.exit("navigation_views: no decisions_*.csv in " + directory)
    for name in files:
        for row in csv.DictReader(open(name)):
            x, y = float(row["robot_x"]), float(row["robot_y"])
            yaw, speed = float(row["robot_yaw"]), float(row["robot_mps"])
            vx, vy = map(float, row["people"].split(";")[0].split())
            if speed > 0.05 and abs(y) < 1.2:
                moving += 1
                off_axis += abs(math.remainder(yaw, 2 * math.pi)) > HALF_VIEW_RAD
            if 1.5 <= math.hypot(vx - x, vy - y) <= 6.0 and vx > x:
                ahead += 1
                bearing = math.remainder(math.atan2(vy - y, vx - x) - yaw, 2 * math.pi)
                unseen += abs(bearing) > HALF_VIEW_RAD
            for circle in filter(None, row["avoided"].split(";")):
                fields = circle.split()
                if not fields[0].startswith(VISITOR_TAG):
                    continue
                tracked += 1
                stale += math.hypot(float(fields[1]) - vx, float(fields[2]) - vy) > 2.0
    pct = lambda a, b: 100.0 * a / max(1, b)
    print(f"{directory}: {len(files)} seeds")
    print(f"  moving ticks {moving}, heading > 21.5 deg off the corridor {pct(off_axis, moving):.1f} %")
    print(f"  visitor 1.5-6 m ahead {ahead} ticks, outside the view {pct(unseen, ahead):.1f} %")
    print(f"  ticks avoiding a visitor track {tracked}, more than 2 m off the truth {stale} "
          f"({pct(stale, tracked):.1f} %)")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for d in sys.argv[1:]:
        views(d)

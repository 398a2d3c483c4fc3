#!/usr/bin/python3
"""Pictures of one simulated run (scripts/demo): the path driven and the tag map, and the
camera frames that scripts/grab_frames.py saved.

Usage: plot_sim_run.py BAG WORLD_YAML OUT_DIR [FRAMES_DIR]
Writes OUT_DIR/path.png: the corridor (walls, furniture, landmark tags), the robot's true path
(ground_truth/odom) and its wheel odometry (odom, mapped by the fixed map -> odom), the final
posterior grids of the obstacles (rfid/posterior/tag_2*), and every final tag estimate
joined to where the tag really is. With FRAMES_DIR, also OUT_DIR/camera_frames.png.
"""
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rosbag  # noqa: E402
import yaml  # noqa: E402


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def read_bag(path):
    run = {"truth": [], "odom": [], "grids": {}, "estimates": None, "objects": None,
           "map_odom": None}
    with rosbag.Bag(path) as bag:
        for topic, m, _ in bag.read_messages():
            if topic == "/ground_truth/odom":
                run["truth"].append((m.pose.pose.position.x, m.pose.pose.position.y))
            elif topic == "/odom":
                run["odom"].append((m.pose.pose.position.x, m.pose.pose.position.y))
            elif topic.startswith("/rfid/posterior/"):
                run["grids"][topic.rsplit("/", 1)[1]] = m
            elif topic == "/rfid/tag_estimates":
                run["estimates"] = m
            elif topic == "/ground_truth/objects":
                run["objects"] = m
            elif topic == "/tf_static":
                for t in m.transforms:
                    if t.header.frame_id == "map" and t.child_frame_id == "odom":
                        run["map_odom"] = t.transform
    return run


def draw_world(ax, world):
    for w in world["walls"]:
        ax.plot([w["from"][0], w["to"][0]], [w["from"][1], w["to"][1]], "-", color="#555555",
                lw=2.5)
    for o in world.get("obstacles", []):
        d = o["description"]
        length, width, yaw = d["footprint_length_m"], d["footprint_width_m"], o.get("yaw_rad", 0)
        c, s = math.cos(yaw), math.sin(yaw)
        corners = [(sx * length / 2, sy * width / 2) for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1), (1, 1))]
        xs = [o["x_m"] + c * u - s * v for u, v in corners]
        ys = [o["y_m"] + s * u + c * v for u, v in corners]
        ax.fill(xs, ys, color="#d98c5f", alpha=0.5)
        ax.text(o["x_m"], o["y_m"] + 0.45, d.get("label", o["id"]), fontsize=7, ha="center")
    for l in world.get("landmarks", []):
        ax.plot(l["x_m"], l["y_m"], "s", color="black", ms=3)


def main():
    bag, world_path, out = sys.argv[1:4]
    frames_dir = sys.argv[4] if len(sys.argv) > 4 else None
    world = yaml.safe_load(open(world_path))
    run = read_bag(bag)

    fig, ax = plt.subplots(figsize=(15, 5.5), constrained_layout=True)
    for tag, g in run["grids"].items():
        if not tag.startswith("tag_2"):
            continue  # obstacles only: landmarks would hide the path, people walk (smeared)
        p = np.array(g.data, dtype=float).reshape(g.info.height, g.info.width)
        x0, y0, res = g.info.origin.position.x, g.info.origin.position.y, g.info.resolution
        ax.imshow(np.ma.masked_less(p, 2), origin="lower", cmap="magma_r", alpha=0.8,
                  extent=[x0, x0 + g.info.width * res, y0, y0 + g.info.height * res],
                  vmin=0, vmax=100, interpolation="nearest")
    draw_world(ax, world)
    if run["truth"]:
        t = np.array(run["truth"])
        ax.plot(t[:, 0], t[:, 1], "-", color="#2a9d2a", lw=2, label="true path (ground truth)")
    if run["odom"] and run["map_odom"] is not None:
        mo = run["map_odom"]
        yaw = yaw_of(mo.rotation)
        o = np.array(run["odom"])
        xs = mo.translation.x + math.cos(yaw) * o[:, 0] - math.sin(yaw) * o[:, 1]
        ys = mo.translation.y + math.sin(yaw) * o[:, 0] + math.cos(yaw) * o[:, 1]
        ax.plot(xs, ys, "--", color="#d62728", lw=1.5, label="wheel odometry")
    truth = {o.tag_id: o for o in run["objects"].objects} if run["objects"] else {}
    if run["estimates"]:
        first = True
        for e in run["estimates"].estimates:
            x, y = e.pose.pose.position.x, e.pose.pose.position.y
            ax.plot(x, y, "+", color="#1f4fd6", ms=9, mew=2,
                    label="RFID tag estimates (argmax)" if first else None)
            if e.tag_id in truth:
                tp = truth[e.tag_id].pose.position
                ax.plot([x, tp.x], [y, tp.y], "-", color="#1f4fd6", lw=0.7)
            first = False
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (map)")
    ax.set_ylabel("y [m] (map)")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("Simulated run: path driven, posteriors of the obstacles (dark = probable), "
                 "each tag estimate joined to its true position")
    fig.savefig(os.path.join(out, "path.png"), dpi=80)

    frames = sorted(glob.glob(os.path.join(frames_dir, "frame_*.png"))) if frames_dir else []
    if frames:
        cols = 2
        rows = (len(frames) + 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(12, 4.6 * rows), constrained_layout=True)
        for ax, f in zip(np.atleast_1d(axes).flat, frames):
            ax.imshow(plt.imread(f))
            ax.axis("off")
        for ax in list(np.atleast_1d(axes).flat)[len(frames):]:
            ax.axis("off")
        fig.savefig(os.path.join(out, "camera_frames.png"), dpi=80)


if __name__ == "__main__":
    main()

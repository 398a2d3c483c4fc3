#!/usr/bin/python3
"""Plots a tag's posterior after 1, 5 and all updates, with the robot's path and the truth.

Usage: plot_posteriors.py DUMP_DIR TAG_ID TRUTH_JSON OUT.png
DUMP_DIR is what `localize_tags --dump-dir` wrote; TRUTH_JSON what `make_rfid_bag
--truth-json` wrote. The fourth panel zooms on the final posterior.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ANTENNA_COLOURS = {"0": "#4da6ff", "1": "#9cff57"}


def load_grid(path):
    with open(path) as f:
        x0, y0, res, nx, ny, updates, stamp = f.readline().split()
        p = np.array(f.readline().split(), dtype=float)
    return float(x0), float(y0), float(res), p.reshape(int(ny), int(nx)), int(updates), float(stamp)


def credible_mask(p, mass=0.9):
    order = np.argsort(p, axis=None)[::-1]
    k = int(np.searchsorted(np.cumsum(p.flat[order]), mass)) + 1
    mask = np.zeros(p.size, dtype=bool)
    mask[order[:k]] = True
    return mask.reshape(p.shape), k


def draw(ax, grid, rows, truth, title, zoom=None):
    x0, y0, res, p, updates, stamp = grid
    ny, nx = p.shape
    extent = [x0, x0 + nx * res, y0, y0 + ny * res]
    ax.imshow(p / p.max(), origin="lower", extent=extent, cmap="magma", vmin=0, vmax=1,
              interpolation="nearest")
    mask, k = credible_mask(p)
    xs = x0 + (np.arange(nx) + 0.5) * res
    ys = y0 + (np.arange(ny) + 0.5) * res
    ax.contour(xs, ys, mask.astype(float), levels=[0.5], colors="cyan", linewidths=1.2)
    for antenna, colour in ANTENNA_COLOURS.items():
        sel = [r for r in rows if r["antenna"] == antenna and float(r["t"]) <= stamp + 1e-9]
        if not sel:
            continue
        px = np.array([float(r["x"]) for r in sel])
        py = np.array([float(r["y"]) for r in sel])
        seen = np.array([r["seen"] == "1" for r in sel])
        ax.plot(px, py, "-", color=colour, lw=0.8, label="antenna %s path" % antenna)
        ax.plot(px[seen], py[seen], ".", color=colour, ms=4, label="antenna %s read" % antenna)
    iy, ix = np.unravel_index(np.argmax(p), p.shape)
    ax.plot(truth["x"], truth["y"], "wx", ms=11, mew=2.5, label="true tag")
    ax.plot(xs[ix], ys[iy], "+", color="red", ms=13, mew=2, label="estimate (argmax)")
    ax.set_title("%s\n%d updates, 90%% area %.3f m$^2$" % (title, updates, k * res * res),
                 fontsize=10)
    if zoom:
        ax.set_xlim(xs[ix] - zoom, xs[ix] + zoom)
        ax.set_ylim(ys[iy] - zoom, ys[iy] + zoom)
    else:
        all_x = [float(r["x"]) for r in rows] + [extent[0], extent[1]]
        ax.set_xlim(min(all_x), max(all_x))
        ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (map)")


def main():
    dump, tag, truth_path, out = sys.argv[1:5]
    truth = {t["tag_id"]: t for t in json.load(open(truth_path))}[tag]
    rows = list(csv.DictReader(open(os.path.join(dump, "path.csv"))))
    grid = lambda s: load_grid(os.path.join(dump, "posterior_%s_%s.txt" % (tag, s)))  # noqa: E731
    fig, axes = plt.subplots(1, 4, figsize=(19, 4.8), constrained_layout=True,
                             gridspec_kw={"width_ratios": [1, 1, 1, 0.8]})
    draw(axes[0], grid("1"), rows, truth, "first detection")
    draw(axes[1], grid("5"), rows, truth, "after 5 updates")
    draw(axes[2], grid("final"), rows, truth, "end of the pass")
    draw(axes[3], grid("final"), rows, truth, "end of the pass, zoomed", zoom=0.6)
    axes[0].set_ylabel("y [m] (map)")
    axes[2].legend(loc="lower right", fontsize=7, framealpha=0.8)
    fig.suptitle("Posterior of tag %s: bright = probable, cyan = 90%% credible region" % tag)
    fig.savefig(out, dpi=85)


if __name__ == "__main__":
    main()

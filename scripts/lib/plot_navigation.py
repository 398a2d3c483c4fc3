#!/usr/bin/python3
"""Figures of one seed of scripts/eval navigation: DIR/route.png (the corridor, its furniture,
the true path, the estimated path, every local route planned around an obstacle or a person,
and where the walkers truly went, from decisions_SEED.csv) and DIR/localization.png (position error over time of the fused estimate, of odometry
alone, and of each landmark fix).
Usage: plot_navigation.py WORLD_YAML DIR SEED"""
import csv
import math
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402


def rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def walkers(d, seed):
    """Each walking person's true centres at the planning ticks, or nothing without the
    decision records: [[(x, y), ...] per person that moved]."""
    try:
        f = open('%s/decisions_%s.csv' % (d, seed))
    except OSError:
        return []
    with f:
        people = [[tuple(float(v) for v in q.split()) for q in r['people'].split(';')]
                  for r in csv.DictReader(f)]
    paths = [list(p) for p in zip(*people)] if people else []
    return [p for p in paths if math.dist(p[0], p[-1]) > 0.0 or len(set(p)) > 1]


def main():
    world_file, d, seed = sys.argv[1], sys.argv[2], sys.argv[3]
    world = yaml.safe_load(open(world_file))
    track = rows('%s/track_%s.csv' % (d, seed))
    fixes = rows('%s/fixes_%s.csv' % (d, seed))
    plans = rows('%s/plans_%s.csv' % (d, seed))

    fig, ax = plt.subplots(figsize=(14, 4.2))
    for w in world['walls']:
        ax.plot([w['from'][0], w['to'][0]], [w['from'][1], w['to'][1]], color='0.3', lw=2)
    for o in world['obstacles']:
        r = o['description']['radius_m']
        ax.add_patch(plt.Circle((o['x_m'], o['y_m']), r, color='tab:red', alpha=0.3))
        ax.text(o['x_m'], o['y_m'], o['id'].replace('_', ' '), ha='center', fontsize=7)
    for p in world['people']:
        xs, ys = p['path'][0::2], p['path'][1::2]
        ax.plot(xs, ys, ':', color='tab:purple', lw=1)
        ax.text(xs[0], ys[0] - 0.15, p['id'] + ' walks', fontsize=7, color='tab:purple')
    for lm in world['landmarks']:
        ax.plot(lm['x_m'], lm['y_m'], 's', color='k', ms=3)
    for k in sorted({int(p['plan']) for p in plans}):
        pts = [p for p in plans if int(p['plan']) == k]
        ax.plot([p['x'] for p in pts], [p['y'] for p in pts], '-', color='tab:orange', lw=0.8,
                alpha=0.6, label='local routes planned (OMPL)' if k == 0 else None)
    walked = walkers(d, seed)
    for i, pts in enumerate(walked):
        ax.plot([q[0] for q in pts], [q[1] for q in pts], '-', color='tab:purple', lw=0.8,
                alpha=0.7, label='where the walkers went' if i == 0 else None)
    ax.plot([t['truth_x'] for t in track], [t['truth_y'] for t in track], color='tab:blue',
            lw=2, label='true path')
    ax.plot([t['est_x'] for t in track], [t['est_y'] for t in track], '--', color='tab:green',
            lw=1, label='estimate (landmarks + odometry)')
    ax.set_aspect('equal')
    ax.set_xlim(-1.2, 16.2)
    ax.set_ylim(-1.4, 2.2)
    ax.set_xlabel('x [m]')
    ax.set_ylabel('y [m]')
    ax.set_title('go_to_node F from A, seed %s: route A B C D F, avoidance, localization' % seed)
    ax.legend(loc='upper left', fontsize=8, ncol=3)
    fig.tight_layout()
    fig.savefig('%s/route.png' % d, dpi=110)

    fig, ax = plt.subplots(figsize=(10, 3.8))
    t = [r['time_s'] for r in track]
    ax.plot(t, [math.hypot(r['est_x'] - r['truth_x'], r['est_y'] - r['truth_y']) for r in track],
            color='tab:green', label='fused estimate (EKF)')
    # Odometry starts at the world's start in its own frame: compare its drift from there.
    x0, y0 = track[0]['truth_x'] - track[0]['odom_x'], track[0]['truth_y'] - track[0]['odom_y']
    ax.plot(t, [math.hypot(r['odom_x'] + x0 - r['truth_x'], r['odom_y'] + y0 - r['truth_y'])
                for r in track], color='0.5', label='odometry alone')
    ax.plot([f['time_s'] for f in fixes if f['ls_ok']],
            [math.hypot(f['ls_x'] - f['truth_x'], f['ls_y'] - f['truth_y']) for f in fixes
             if f['ls_ok']], '.', color='tab:blue', ms=4, label='landmark fixes (least squares)')
    ax.set_xlabel('time [s]')
    ax.set_ylabel('position error [m]')
    ax.set_ylim(bottom=0)
    ax.set_title('Localization error against the truth, seed %s' % seed)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig('%s/localization.png' % d, dpi=110)
    print('wrote %s/route.png and %s/localization.png' % (d, d))


if __name__ == '__main__':
    main()

#!/usr/bin/env python3
"""Covering capsules for a link mesh (how grasp/hands/barrett.json's collision capsules were made).

Usage: fit_capsules.py MESH.stl AXIS NY NZ [SHRINK] [YMIN YMAX]
AXIS is 0, 1, 2 or pca (the vertices' longest principal direction). Only vertices with YMIN <= y < YMAX are
fitted when given. The vertices are binned in an NY x NZ grid across AXIS; each bin becomes a capsule along AXIS whose
segment spans the bin's extent shortened by SHRINK (fraction of the radius) at both ends, with the radius that
contains every vertex of the bin. Prints JSON capsules [ax, ay, az, bx, by, bz, r] and the worst bulge."""
import json, struct, sys
import numpy as np


def load_stl(path):
    data = open(path, 'rb').read()
    n = struct.unpack('<I', data[80:84])[0]
    rec = np.frombuffer(data[84:84 + 50 * n], dtype=np.dtype([('n', '<f4', 3), ('v', '<f4', (3, 3)), ('a', '<u2')]))
    return np.unique(rec['v'].reshape(-1, 3).astype(float), axis=0)


def seg_dist(P, a, b):
    d = b - a
    t = np.clip((P - a) @ d / max(d @ d, 1e-30), 0, 1) if d @ d > 0 else np.zeros(len(P))
    return np.linalg.norm(P - (a + t[:, None] * d), axis=1)


def fit(V, axis, ny, nz, shrink=0.5):
    others = [k for k in range(3) if k != axis]
    lo, hi = V.min(0), V.max(0)
    caps = []
    iy = np.minimum((ny * (V[:, others[0]] - lo[others[0]]) / (hi[others[0]] - lo[others[0]] + 1e-12)).astype(int), ny - 1)
    iz = np.minimum((nz * (V[:, others[1]] - lo[others[1]]) / (hi[others[1]] - lo[others[1]] + 1e-12)).astype(int), nz - 1)
    for a in range(ny):
        for b in range(nz):
            P = V[(iy == a) & (iz == b)]
            if len(P) == 0: continue
            c = 0.5 * (P.min(0) + P.max(0))
            e0, e1 = c.copy(), c.copy()
            e0[axis], e1[axis] = P[:, axis].min(), P[:, axis].max()
            r = seg_dist(P, e0, e1).max()
            for _ in range(3):  # pull the ends in so the caps do not overshoot, keeping the radius covering
                s = min(shrink * r, 0.45 * (e1[axis] - e0[axis]))
                f0, f1 = e0.copy(), e1.copy(); f0[axis] += s; f1[axis] -= s
                r = seg_dist(P, f0, f1).max()
            caps.append([*map(float, f0), *map(float, f1), float(r)])
    return caps


if __name__ == '__main__':
    V = load_stl(sys.argv[1])
    if len(sys.argv) > 7:
        V = V[(V[:, 1] >= float(sys.argv[6])) & (V[:, 1] < float(sys.argv[7]))]
    shrink = float(sys.argv[5]) if len(sys.argv) > 5 else 0.5
    if sys.argv[2] == 'pca':
        c = V.mean(0); R = np.linalg.svd(V - c)[2]  # rows: principal directions
        caps = fit((V - c) @ R.T, 0, int(sys.argv[3]), int(sys.argv[4]), shrink)
        caps = [[*(np.array(k[:3]) @ R + c), *(np.array(k[3:6]) @ R + c), k[6]] for k in caps]
    else:
        caps = fit(V, int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), shrink)
    inside = np.zeros(len(V), bool)
    for c in caps:
        inside |= seg_dist(V, np.array(c[:3]), np.array(c[3:6])) <= c[6] + 1e-12
    print(json.dumps([[round(x, 5) for x in c[:6]] + [round(c[6] + 5e-5, 5)] for c in caps]))
    print('covered', inside.all(), 'capsules', len(caps), 'max radius', max(c[6] for c in caps), file=sys.stderr)

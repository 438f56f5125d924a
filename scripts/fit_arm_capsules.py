#!/usr/bin/env python3
"""Collision capsules for a robot file's arm links, fitted to the collision meshes of the arm's URDF (how the
capsules of grasp/robots/ur5e.json and panda.json were made).

Usage: fit_arm_capsules.py ROBOT.json URDF URDF_BASE_LINK LINK=URDF_LINK[:K] ... [--write]

ROBOT.json is a graspkit robot file with a DH table; URDF_BASE_LINK is the URDF link whose frame is DH frame 0;
each LINK=URDF_LINK pairs a link of the robot file (its base or a chain row's "link") with the URDF link that moves
with it, K (default 3) the most capsules to fit to it. The script checks at random joint values that each pair
differs by a constant transform (the URDF's frames are not the DH frames), expresses the URDF collision meshes
(binary STL) in the DH frames, and fits capsules that contain the whole surface (its vertices and points 5 mm
apart on every triangle; the base's capsules raised to stand on its z = 0 plane): one along the principal direction,
for k = 1..K: k clusters (k-means), each a capsule along whichever of its principal directions and the frame's axes
makes it smallest, points reassigned to the capsule they stand least out of; the smallest k whose capsules' volume
is within 10 % of the least. Prints the capsules; --write puts them into ROBOT.json."""
import json, math, struct, sys, xml.etree.ElementTree as ET
import numpy as np


def rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return (np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]]) @ np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]]) @
            np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]]))


def origin(e):
    m = np.eye(4)
    if e is not None:
        m[:3, :3] = rpy(*[float(v) for v in e.get('rpy', '0 0 0').split()])
        m[:3, 3] = [float(v) for v in e.get('xyz', '0 0 0').split()]
    return m


def turn(axis, t):
    a = np.array(axis) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) + math.sin(t) * k + (1 - math.cos(t)) * k @ k
    return m


def urdf_poses(root, q):
    joints = [(j.get('name'), j.get('type'), j.find('parent').get('link'), j.find('child').get('link'), origin(j.find('origin')),
               [float(v) for v in (j.find('axis').get('xyz') if j.find('axis') is not None else '1 0 0').split()])
              for j in root.findall('joint')]
    children = {j[3] for j in joints}
    poses = {l.get('name'): None for l in root.findall('link')}
    for name in poses:
        if name not in children: poses[name] = np.eye(4)
    pending = joints
    while pending:
        rest = []
        for name, kind, parent, child, o, axis in pending:
            if poses[parent] is None: rest.append((name, kind, parent, child, o, axis)); continue
            m = poses[parent] @ o
            if kind in ('revolute', 'continuous'): m = m @ turn(axis, q.get(name, 0.0))
            poses[child] = m
        pending = rest
    return poses


def dh_frames(robot, q):
    def rz(t): m = np.eye(4); m[:2, :2] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]; return m
    def rx(t): m = np.eye(4); m[1:3, 1:3] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]; return m
    def tr(x, z): m = np.eye(4); m[0, 3], m[2, 3] = x, z; return m
    frames = [np.eye(4)]
    for row, t in zip(robot['chain'], q):
        a, d, al, th = row.get('a', 0), row.get('d', 0), row.get('alpha', 0), row.get('theta', 0) + t
        step = rz(th) @ tr(0, d) @ tr(a, 0) @ rx(al) if robot['dh'] == 'standard' else rx(al) @ tr(a, 0) @ rz(th) @ tr(0, d)
        frames.append(frames[-1] @ step)
    return frames


def load_stl(path, spacing=0.005):
    """The mesh's surface as points: its vertices and points on every triangle no farther than `spacing` apart (a
    tube's triangles span its whole length with vertices only at its ends)."""
    data = open(path, 'rb').read()
    n = struct.unpack('<I', data[80:84])[0]
    rec = np.frombuffer(data[84:84 + 50 * n], dtype=np.dtype([('n', '<f4', 3), ('v', '<f4', (3, 3)), ('a', '<u2')]))
    T = rec['v'].astype(float)
    points = [T.reshape(-1, 3)]
    for a, b, c in T:
        k = int(np.ceil(max(np.linalg.norm(b - a), np.linalg.norm(c - a), np.linalg.norm(c - b)) / spacing))
        if k < 2: continue
        u, v = np.meshgrid(np.arange(k + 1) / k, np.arange(k + 1) / k)
        keep = (u + v) <= 1
        points.append(a + np.outer(u[keep], b - a) + np.outer(v[keep], c - a))
    return np.unique(np.vstack(points).round(9), axis=0)


def segment_distance(P, a, b):
    d = b - a
    t = np.clip((P - a) @ d / (d @ d), 0, 1) if d @ d > 0 else np.zeros(len(P))
    return np.linalg.norm(P - (a + t[:, None] * d), axis=1)


def directions(P):
    """The cloud's principal directions and the frame's axes (joint housings are cylinders about them)."""
    c = P.mean(0)
    return list(np.linalg.svd(P - c, full_matrices=False)[2]) + list(np.eye(3))


def axis_point(P, u, steps=200):
    """A point of the capsule's axis: the centre of the smallest circle about the points seen along u
    (Badoiu-Clarkson: step towards the farthest point by 1/(k+1))."""
    c = P.mean(0)
    Q = P - np.outer(P @ u, u)  # the points projected onto the plane normal to u
    c = c - (c @ u) * u
    for k in range(steps):
        far = Q[np.argmax(np.linalg.norm(Q - c, axis=1))]
        c = c + (far - c) / (k + 2)
    return c


def capsule(P, u):
    """The smallest capsule along u about the points: its ends pulled in from the points' extent by whichever of a
    few fractions of the radius gives the least volume (end caps that neither overshoot nor fatten the radius)."""
    c = axis_point(P, u)
    t = (P - c) @ u
    lo, hi = t.min(), t.max()
    r0 = np.linalg.norm((P - c) - np.outer(t, u), axis=1).max()  # the radius about the axis
    best = None
    for f in (0.0, 0.25, 0.5, 0.75, 1.0):
        s = min(f * r0, 0.5 * (hi - lo))
        a, b = c + (lo + s) * u, c + (hi - s) * u
        r = segment_distance(P, a, b).max()
        volume = math.pi * r * r * np.linalg.norm(b - a) + 4 / 3 * math.pi * r ** 3
        if best is None or volume < best[3]: best = (a, b, r, volume)
    return best


def best_capsule(P):
    if len(P) < 2: return P[0], P[0], 1e-4, 0.0
    return min((capsule(P, u) for u in directions(P)), key=lambda c: c[3])


def kmeans(P, k, rng):
    """Lloyd's k-means from k-means++ seeds."""
    centres = [P[rng.integers(len(P))]]
    for _ in range(1, k):
        d = np.min([np.sum((P - c) ** 2, axis=1) for c in centres], axis=0)
        centres.append(P[rng.choice(len(P), p=d / d.sum())])
    C = np.array(centres)
    for _ in range(20):
        label = np.argmin(((P[:, None, :] - C[None]) ** 2).sum(2), axis=1)
        C = np.array([P[label == j].mean(0) if (label == j).any() else C[j] for j in range(k)])
    return label


def fit(P, most, rng):
    """For k = 1..most: k clusters (k-means), a capsule each, points reassigned to the capsule they stand least out
    of, a few rounds; the smallest k whose total volume is within 10 % of the least over all k."""
    sample = P[rng.choice(len(P), min(len(P), 6000), replace=False)]
    tries = []
    for k in range(1, most + 1):
        label = kmeans(sample, k, rng) if k > 1 else np.zeros(len(sample), int)
        for _ in range(6):
            caps = [best_capsule(sample[label == j]) for j in range(k) if (label == j).sum() >= 2]
            out = np.array([segment_distance(sample, a, b) - r for a, b, r, _ in caps])
            new = np.argmin(out, axis=0)
            if (len(caps) == k and (new == label).all()): break
            label = new
            k = len(caps)
        # Covering every point of the surface, not only the sample: each point to the capsule it stands least out of.
        out = np.array([segment_distance(P, a, b) - r for a, b, r, _ in caps])
        owner = np.argmin(out, axis=0)
        covering = []
        for j, (a, b, r, _) in enumerate(caps):
            mine = P[owner == j]
            if len(mine) == 0: continue
            r = segment_distance(mine, a, b).max()
            covering.append((a, b, r, math.pi * r * r * np.linalg.norm(b - a) + 4 / 3 * math.pi * r ** 3))
        tries.append(covering)
    least = min(sum(c[3] for c in t) for t in tries)
    return next(t for t in tries if sum(c[3] for c in t) <= 1.1 * least)


def main():
    args = [a for a in sys.argv[1:] if a != '--write']
    robot_file, urdf_file, urdf_base = args[:3]
    pairs = {}
    for spec in args[3:]:
        ours, theirs = spec.split('=')
        theirs, most = (theirs.split(':') + ['3'])[:2]
        pairs[ours] = (theirs, int(most))
    robot = json.load(open(robot_file))
    urdf = ET.parse(urdf_file).getroot()
    rows = [j for j in urdf.findall('joint') if j.get('type') in ('revolute', 'continuous')]
    names = [j.get('name') for j in rows][:len(robot['chain'])]
    ours = [robot['base']['name']] + [r['link'] for r in robot['chain']]
    rng = np.random.default_rng(1)
    offsets = {}
    for trial in range(6):
        q = rng.uniform(-2.5, 2.5, len(names))
        poses = urdf_poses(urdf, dict(zip(names, q)))
        frames = dh_frames(robot, q)
        to_base = np.linalg.inv(poses[urdf_base])
        for i, link in enumerate(ours):
            if link not in pairs: continue
            rel = np.linalg.inv(frames[i]) @ to_base @ poses[pairs[link][0]]
            if link in offsets and np.abs(rel - offsets[link]).max() > 1e-6:
                sys.exit('%s and %s do not move together (joint names or order differ?)' % (link, pairs[link][0]))
            offsets[link] = rel
    base_dir = urdf_file.rsplit('/', 1)[0] if '/' in urdf_file else '.'
    result = {}
    for link, (theirs, most) in pairs.items():
        element = urdf.find("link[@name='%s']" % theirs)
        points = []
        for c in element.findall('collision'):
            mesh = c.find('geometry/mesh')
            if mesh is None: continue
            V = load_stl(base_dir + '/' + mesh.get('filename'))
            points.append((offsets[link] @ origin(c.find('origin')) @ np.c_[V, np.ones(len(V))].T).T[:, :3])
        P = np.vstack(points)
        caps = fit(P, most, np.random.default_rng(7))
        covered = np.zeros(len(P), bool)
        for a, b, r, _ in caps: covered |= segment_distance(P, a, b) <= r + 1e-12
        assert covered.all()
        if link == robot['base']['name']:
            # The base stands on its z = 0 plane (a table): a capsule reaching below it is raised to stand on it (the
            # vertices it then leaves out lie on the floor, where nothing else can be).
            caps = [(a + [0, 0, max(0.0, r - min(a[2], b[2]))], b + [0, 0, max(0.0, r - min(a[2], b[2]))], r, v)
                    for a, b, r, v in caps]
        result[link] = [[round(float(x), 5) for x in (*a, *b)] + [round(float(r) + 5e-5, 5)] for a, b, r, _ in caps]
        hull = np.prod(P.max(0) - P.min(0))
        print('%-16s %-18s %d surface points, %d capsules (volume %.2f of the box around the mesh), radii %s' % (
            link, theirs, len(P), len(caps), sum(c[3] for c in caps) / hull,
            ' '.join('%.4f' % c[6] for c in result[link])), file=sys.stderr)
    print(json.dumps(result))
    if '--write' in sys.argv:
        if robot['base']['name'] in result: robot['base']['capsules'] = result[robot['base']['name']]
        for row in robot['chain']:
            if row['link'] in result: row['capsules'] = result[row['link']]
        text = open(robot_file).read()
        # Keep the file's layout: replace each "capsules": [...] of the links fitted, in order.
        for name in [robot['base']['name']] + [r['link'] for r in robot['chain']]:
            if name not in result: continue
            key = '"name": "%s"' % name if name == robot['base']['name'] else '"link": "%s"' % name
            at = text.index(key)
            start = text.index('"capsules": [', at)
            depth, end = 0, start + len('"capsules": ')
            for end in range(start + len('"capsules": '), len(text)):
                depth += {'[': 1, ']': -1}.get(text[end], 0)
                if depth == 0: break
            text = text[:start] + '"capsules": ' + json.dumps(result[name]) + text[end + 1:]
        open(robot_file, 'w').write(text)


if __name__ == '__main__':
    main()

#!/usr/bin/env python3
"""The grasp suite: every hand against every object, one table (issue 20).

Each (hand, object) pair is one `graspkit plan` (a seed, one grasp asked for); the table says whether a
force-closure grasp was found, its epsilon, the candidates tried and the time, and with --physics whether the
grasp holds in MuJoCo (SPEC section 15). A pair counts against a hand only where the object fits it: the object's
thinnest width (across its principal axes) is at most the hand's span (`graspkit hand --json`, the widest
distance between two open fingertips) and, for a hand that cannot close fully (`narrowest` > 0: gripper3's
fingertips stop 1 cm apart), some pinch of the object (from a surface point straight in to where the line
leaves it facing back) is within the hand's opening: gripper3 cannot hold a 4 mm plate or a 3 mm bowl wall.

Hands: the shipped ones, the URDF fixture gripper, the URDF hands of ../shared/data when present, and with
--dex-urdf DIR every hand of a checkout of github.com/dexsuite/dex-urdf (MIT, each hand with its own licence in
its folder; --fetch clones it there), and with --airobot DIR the Robotiq 2F-140 of a checkout of
github.com/Improbable-AI/airobot (MIT; a parallel jaw on a four-bar linkage of mimic joints), and with
--robotiq85 DIR the Robotiq 2F-85 of a checkout of github.com/a-price/robotiq_arg85_description (BSD; its mimic
joints' limits contradict their couplings, as public linkage URDFs often have them). Objects: the
bundled scans, thin and flat ones made here as surfaces of revolution (a screwdriver, a pen, a plate), a
CAD-style mug whose handle is a second shell through its wall, and any mesh of --object-dir.

    bench/grasp_suite.py build/cli/graspkit --markdown suite.md
    bench/grasp_suite.py build/cli/graspkit --small --require 1.0   # CI: fails unless every fitting pair grasps
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(ROOT, "..", "shared", "data")
DEX_URDF = "https://github.com/dexsuite/dex-urdf"
DEX_URDF_COMMIT = "93505db"
AIROBOT = "https://github.com/Improbable-AI/airobot"
AIROBOT_COMMIT = "1baf187"
ROBOTIQ85 = "https://github.com/a-price/robotiq_arg85_description"
ROBOTIQ85_COMMIT = "a65190b"
# The Robotiq 2F-85 of robotiq_arg85_description (BSD): a four-bar linkage whose mimic joints of multiplier -1
# keep the limits of the other side, [0, 0.8757]; its meshes are package:// files of the checkout.
ROBOTIQ85_URDF = os.path.join("robots", "robotiq_arg85_description.URDF")
# The Robotiq 2F-140 of airobot's UR5e (MIT): a parallel jaw on a four-bar linkage of mimic joints.
AIROBOT_ROBOTIQ = os.path.join("src", "airobot", "urdfs", "ur5e_2f140_pybullet.urdf") + "#robotiq_arg2f_coupling"


def revolve(profile, segments=48):
    """A closed surface of revolution about z from a profile of (r, z) points that starts and ends on the axis."""
    assert profile[0][0] == 0 and profile[-1][0] == 0
    vertices, rings = [], []
    for r, z in profile:
        if r == 0:
            rings.append([len(vertices)])
            vertices.append((0.0, 0.0, z))
        else:
            rings.append(list(range(len(vertices), len(vertices) + segments)))
            vertices += [(r * math.cos(2 * math.pi * k / segments), r * math.sin(2 * math.pi * k / segments), z)
                         for k in range(segments)]
    faces = []
    for a, b in zip(rings, rings[1:]):
        for k in range(segments):
            k1 = (k + 1) % segments
            if len(a) == 1:
                faces.append((a[0], b[k1], b[k]))
            elif len(b) == 1:
                faces.append((a[k], a[k1], b[0]))
            else:
                faces += [(a[k], a[k1], b[k1]), (a[k], b[k1], b[k])]
    return vertices, faces


# Thin and flat objects (metres): profiles from the axis at the bottom to the axis at the top, outward normals.
MADE_OBJECTS = {
    # A 10 cm handle 3.2 cm across, a 10 cm shaft 6 mm across.
    "screwdriver": [(0, 0), (0.016, 0), (0.016, 0.1), (0.003, 0.1), (0.003, 0.2), (0, 0.2)],
    # 14 cm long, 1.2 cm across, a conical tip.
    "pen": [(0, 0), (0.006, 0), (0.006, 0.125), (0.001, 0.14), (0, 0.14)],
    # A 22 cm dinner plate 4 mm thick: a flat well 14 cm across, a slope, a flat brim 2.5 cm wide.
    "plate": [(0, 0), (0.07, 0), (0.085, 0.016), (0.11, 0.016), (0.11, 0.02), (0.084, 0.02), (0.068, 0.004),
              (0, 0.004)],
}


def cad_mug(segments=48, along=32, around=16):
    """A 9.5 cm mug 8 cm across (a 3 mm wall, a 6 mm bottom) with its handle as a CAD file has it: a second
    closed shell, a capped tube along an arc, whose ends pass through the wall into the cup."""
    vertices, faces = revolve([(0, 0), (0.04, 0), (0.04, 0.095), (0.037, 0.095), (0.037, 0.006), (0, 0.006)],
                              segments)
    centre, radius, tube = np.array([0.04, 0.0, 0.05]), 0.028, 0.006
    first = len(vertices)
    angles = np.radians(np.linspace(-100, 100, along))
    for theta in angles:
        out = np.array([math.cos(theta), 0.0, math.sin(theta)])
        for k in range(around):
            phi = 2 * math.pi * k / around
            vertices.append(tuple(centre + radius * out + tube * (math.cos(phi) * out + math.sin(phi) * np.array([0, 1.0, 0]))))
    tube_faces = []
    for i in range(along - 1):
        for k in range(around):
            a, b = first + i * around + k, first + i * around + (k + 1) % around
            c, d = a + around, b + around
            tube_faces += [(a, b, d), (a, d, c)]
    for i, flip in ((0, False), (along - 1, True)):  # the caps, fanned from each end's centre
        theta = angles[i]
        vertices.append(tuple(centre + radius * np.array([math.cos(theta), 0.0, math.sin(theta)])))
        hub = len(vertices) - 1
        for k in range(around):
            a, b = first + i * around + k, first + i * around + (k + 1) % around
            tube_faces.append((hub, b, a) if not flip else (hub, a, b))
    v = np.array(vertices)
    volume = sum(np.dot(v[a], np.cross(v[b], v[c])) for a, b, c in tube_faces) / 6
    if volume < 0:  # outward
        tube_faces = [(a, c, b) for a, b, c in tube_faces]
    return vertices, faces + tube_faces


def write_off(path, vertices, faces):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(vertices)} {len(faces)} 0\n")
        f.writelines(f"{x:.9g} {y:.9g} {z:.9g}\n" for x, y, z in vertices)
        f.writelines(f"3 {a} {b} {c}\n" for a, b, c in faces)


def read_mesh(path):
    """(vertices, triangles) of an OBJ or OFF file (polygons fanned); (None, None) for other formats."""
    ext = os.path.splitext(path)[1].lower()
    points, faces = [], []
    with open(path, errors="replace") as f:
        if ext == ".obj":
            for line in f:
                if line.startswith("v "):
                    points.append([float(v) for v in line.split()[1:4]])
                elif line.startswith("f "):
                    ids = [int(w.split("/")[0]) for w in line.split()[1:]]
                    ids = [i - 1 if i > 0 else len(points) + i for i in ids]
                    faces += [[ids[0], ids[k], ids[k + 1]] for k in range(1, len(ids) - 1)]
        elif ext == ".off":
            words = f.read().split()
            if words and words[0] == "OFF":
                n, m = int(words[1]), int(words[2])
                points = [[float(w) for w in words[4 + 3 * i:7 + 3 * i]] for i in range(n)]
                at = 4 + 3 * n
                for _ in range(m):
                    k = int(words[at])
                    ids = [int(w) for w in words[at + 1:at + 1 + k]]
                    faces += [[ids[0], ids[j], ids[j + 1]] for j in range(1, k - 1)]
                    at += 1 + k
    if not points:
        return None, None
    return np.array(points), np.array(faces, dtype=int).reshape(-1, 3)


def pinch_widths(vertices, triangles, samples=300, seed=0):
    """Widths a two-sided pinch could close on: from area-weighted surface points straight into the object,
    the distance to each point where the line leaves it facing back (within 30 degrees)."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    normal = np.cross(b - a, c - a)
    area = np.linalg.norm(normal, axis=1)
    keep = area > 0
    a, b, c, normal, area = a[keep], b[keep], c[keep], normal[keep] / area[keep, None], area[keep]
    rng = np.random.default_rng(seed)
    picked = rng.choice(len(a), samples, p=area / area.sum())
    u, v = rng.random(samples), rng.random(samples)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    origins = a[picked] + u[:, None] * (b[picked] - a[picked]) + v[:, None] * (c[picked] - a[picked])
    e1, e2 = b - a, c - a
    widths = []
    for origin, direction in zip(origins, -normal[picked]):
        p = np.cross(direction, e2)
        det = np.einsum("ij,ij->i", e1, p)
        ok = np.abs(det) > 1e-20
        inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
        s = origin - a
        bu = np.einsum("ij,ij->i", s, p) * inv
        q = np.cross(s, e1)
        bv = (q @ direction) * inv
        t = np.einsum("ij,ij->i", e2, q) * inv
        leaves = ok & (bu >= 0) & (bv >= 0) & (bu + bv <= 1) & (t > 1e-9) & (normal @ direction > math.cos(math.radians(30)))
        widths += list(t[leaves])
    return np.array(widths)


def measure_object(path, graspkit):
    """(the object's smallest extent across its principal axes, its pinch widths or None when unreadable
    here); the axis-aligned box's smallest extent for a format read only by graspkit."""
    points, triangles = read_mesh(path)
    if points is None:
        box = json.loads(subprocess.run([graspkit, "inspect", path, "--json"], capture_output=True, text=True,
                                        check=True).stdout)["bbox"]
        return min(b - a for a, b in zip(box["min"], box["max"])), None
    centred = points - points.mean(axis=0)
    axes = np.linalg.eigh(centred.T @ centred)[1]
    extents = np.ptp(centred @ axes, axis=0)
    return float(extents.min()), pinch_widths(points, triangles)


def fits(description, width, pinches):
    """The object fits a hand when its thinnest width is at most the hand's span and, for a hand that cannot
    close fully (a three-fingertip gripper), some pinch of it is within the hand's opening."""
    if not description:
        return False
    span, narrowest = description["span"], description.get("narrowest", 0)
    if width > span:
        return False
    return narrowest <= 0 or pinches is None or bool(((pinches >= narrowest) & (pinches <= span)).any())


def dex_urdf_hands(directory):
    """One URDF per hand folder of a dex-urdf checkout: the right hand, with its meshes (not the glTF variant)."""
    hands = []
    base = os.path.join(directory, "robots", "hands")
    for name in sorted(os.listdir(base)) if os.path.isdir(base) else []:
        files = sorted(f for f in os.listdir(os.path.join(base, name)) if f.endswith(".urdf") and "glb" not in f)
        right = [f for f in files if "right" in f] or files
        if not right:  # only a glTF variant (dex-urdf's Panda gripper)
            right = sorted(f for f in os.listdir(os.path.join(base, name)) if f.endswith(".urdf"))
        if right:
            hands.append(os.path.join(base, name, right[0]))
    return hands


def default_hands(small):
    hands = ["gripper3", "barrett", "human", os.path.join(ROOT, "tests", "data", "urdf", "jaw_gripper.urdf")]
    if small:
        return hands[1:]
    panda = os.path.join(SHARED, "urdf", "franka_panda", "panda.urdf")
    if os.path.exists(panda):
        hands.append(panda + "#panda_hand")
    barrett = os.path.join(SHARED, "urdf", "barrett_hand", "bhand_model.urdf")
    if os.path.exists(barrett):
        hands.append(barrett)
    return hands


def default_objects(small, made_dir):
    made = {}
    for name, profile in MADE_OBJECTS.items():
        made[name] = os.path.join(made_dir, name + ".off")
        write_off(made[name], *revolve(profile))
    made["cad_mug"] = os.path.join(made_dir, "cad_mug.off")
    write_off(made["cad_mug"], *cad_mug())
    data = os.path.join(ROOT, "tests", "data")
    scans = [os.path.join(data, f) for f in sorted(os.listdir(data)) if f.endswith(".obj")]
    if small:
        return [os.path.join(data, "ycb_006_mustard_bottle.obj"), os.path.join(data, "ycb_025_mug.obj"),
                made["screwdriver"]]
    shared = os.path.join(SHARED, "meshes")
    if os.path.isdir(shared):
        known = {os.path.basename(s) for s in scans}
        scans += [os.path.join(shared, f) for f in sorted(os.listdir(shared))
                  if f.endswith(".obj") and f not in known]
    return scans + list(made.values())


def package_paths(args):
    return [w for p in args.package_path for w in ("--package-path", p)]


def hand_span(graspkit, hand, args):
    out = subprocess.run([graspkit, "hand", hand, "--json"] + package_paths(args), capture_output=True, text=True)
    if out.returncode != 0:
        return None, out.stderr.strip().splitlines()[-1] if out.stderr.strip() else "failed"
    return json.loads(out.stdout), None


def plan(graspkit, hand, obj, args):
    command = [graspkit, "plan", obj, "--hand", hand, "--count", "1", "--seed", str(args.seed), "--threads",
               str(args.threads), "--json"] + package_paths(args)
    if args.physics:
        command += ["--physics", "report"]
    start = time.perf_counter()
    out = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if out.returncode != 0:
        return {"error": (out.stderr.strip().splitlines() or ["failed"])[-1], "wall_s": wall}
    result = json.loads(out.stdout)
    grasps = result.get("grasps", [])
    best = grasps[0] if grasps else None
    row = {"found": bool(best and best.get("force_closure")), "epsilon": best["quality"] if best else None,
           "candidates": result.get("candidates"), "time_ms": result.get("time_ms"), "wall_s": wall}
    if args.physics and best is not None and isinstance(best.get("physics"), dict):
        row["held"] = best["physics"].get("held")
    return row


def name_of(spec):
    base = os.path.basename(spec.split("#")[0])
    return os.path.splitext(base)[0] + ("#" + spec.split("#")[1] if "#" in spec else "")


def markdown(rows, hands, objects):
    lines = ["| hand | span (cm) | " + " | ".join(name_of(o) for o in objects) + " | force closure where it fits |",
             "|---|---:|" + "---|" * len(objects) + "---:|"]
    for hand in hands:
        cells, fits, found = [], 0, 0
        span = None
        for obj in objects:
            r = rows[(hand, obj)]
            span = r.get("span", span)
            if "error" in r:
                cells.append("error")
                continue
            mark = ("ε %.3f" % r["epsilon"]) if r["found"] else "none"
            if "held" in r:
                mark += ", holds" if r["held"] else ", slips"
            if not r["fits"]:
                mark = "(" + mark + ")"
            else:
                fits += 1
                found += r["found"]
            cells.append(mark)
        share = f"{found}/{fits}" + (f" ({100 * found / fits:.0f}%)" if fits else "")
        span_text = "%.1f" % (100 * span) if span else "?"
        lines.append(f"| {name_of(hand)} | {span_text} | " + " | ".join(cells) + f" | {share} |")
    lines.append("")
    lines.append("ε: the best grasp's Ferrari–Canny epsilon (one grasp asked for, seed fixed); none: no "
                 "force-closure grasp; (…): the object does not fit the hand: wider than its span at its thinnest, "
                 "or (gripper3) no pinch of it within the gripper's opening.")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("graspkit", help="the graspkit executable")
    parser.add_argument("--hands", nargs="*", help="hand specs (default: shipped, fixture and ../shared URDFs)")
    parser.add_argument("--dex-urdf", help="a checkout of dexsuite/dex-urdf: every hand in it joins the suite")
    parser.add_argument("--airobot", help="a checkout of Improbable-AI/airobot: its Robotiq 2F-140 joins the suite")
    parser.add_argument("--robotiq85", help="a checkout of a-price/robotiq_arg85_description: its Robotiq 2F-85 joins")
    parser.add_argument("--package-path", action="append", default=[], help="where package:// files are (repeatable)")
    parser.add_argument("--fetch", action="store_true", help="clone those checkouts into their folders first")
    parser.add_argument("--objects", nargs="*", help="meshes (default: bundled scans and made thin objects)")
    parser.add_argument("--object-dir", help="every .obj/.off/.stl/.ply of this folder joins the objects")
    parser.add_argument("--small", action="store_true", help="the CI size: three hands, three objects")
    parser.add_argument("--physics", action="store_true", help="and whether each best grasp holds (MuJoCo)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=0, help="per plan (0: all cores)")
    parser.add_argument("--markdown", help="write the table here")
    parser.add_argument("--json", help="write every row here")
    parser.add_argument("--require", type=float,
                        help="exit 1 unless each hand finds force closure on this share of the objects that fit it")
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="graspkit-suite-") as made_dir:
        hands = args.hands or default_hands(args.small)
        if args.dex_urdf:
            if args.fetch and not os.path.isdir(args.dex_urdf):
                subprocess.run(["git", "clone", "-q", DEX_URDF, args.dex_urdf], check=True)
                subprocess.run(["git", "-C", args.dex_urdf, "checkout", "-q", DEX_URDF_COMMIT], check=True)
            known = {name_of(h) for h in hands}  # dex-urdf's Barrett is ../shared's
            hands += [h for h in dex_urdf_hands(args.dex_urdf) if name_of(h) not in known]
        if args.airobot:
            if args.fetch and not os.path.isdir(args.airobot):
                subprocess.run(["git", "clone", "-q", AIROBOT, args.airobot], check=True)
                subprocess.run(["git", "-C", args.airobot, "checkout", "-q", AIROBOT_COMMIT], check=True)
            hands.append(os.path.join(args.airobot, AIROBOT_ROBOTIQ))
        if args.robotiq85:
            if args.fetch and not os.path.isdir(args.robotiq85):
                subprocess.run(["git", "clone", "-q", ROBOTIQ85, args.robotiq85], check=True)
                subprocess.run(["git", "-C", args.robotiq85, "checkout", "-q", ROBOTIQ85_COMMIT], check=True)
            if os.path.join(args.robotiq85, ROBOTIQ85_URDF) not in hands:
                hands.append(os.path.join(args.robotiq85, ROBOTIQ85_URDF))
            args.package_path.append(args.robotiq85)  # package://robotiq_arg85_description/meshes/... there
        objects = args.objects or default_objects(args.small, made_dir)
        if args.object_dir:
            objects += [os.path.join(args.object_dir, f) for f in sorted(os.listdir(args.object_dir))
                        if os.path.splitext(f)[1].lower() in (".obj", ".off", ".stl", ".ply")]
        measured = {o: measure_object(o, args.graspkit) for o in objects}
        rows, failed = {}, False
        for hand in hands:
            description, error = hand_span(args.graspkit, hand, args)
            span = description["span"] if description else None
            for obj in objects:
                row = {"error": error} if error else plan(args.graspkit, hand, obj, args)
                width, pinches = measured[obj]
                row.update(span=span, width=width, fits=fits(description, width, pinches))
                rows[(hand, obj)] = row
                print(f"{name_of(hand):28s} {name_of(obj):28s} " +
                      (row["error"] if "error" in row else
                       f"{'found' if row['found'] else 'none ':5s} eps {row['epsilon'] or 0:.4f} "
                       f"{row['candidates']} candidates {row['time_ms'] / 1000:.2f} s"
                       + ("" if row["fits"] else " (does not fit)")), flush=True)
            fitting = [rows[(hand, o)] for o in objects if rows[(hand, o)]["fits"]]
            share = sum(r.get("found", False) for r in fitting) / len(fitting) if fitting else 1.0
            if args.require is not None and share < args.require:
                print(f"{name_of(hand)}: force closure on {share:.0%} of the objects that fit it "
                      f"(required {args.require:.0%})", file=sys.stderr)
                failed = True
        table = markdown(rows, hands, objects)
        print(table)
        if args.markdown:
            with open(args.markdown, "w") as f:
                f.write(table + "\n")
        if args.json:
            with open(args.json, "w") as f:
                json.dump([{"hand": h, "object": o, **r} for (h, o), r in rows.items()], f, indent=1)
        times = [r["time_ms"] for r in rows.values() if r.get("time_ms") is not None]
        if times:
            print(f"median plan {statistics.median(times) / 1000:.2f} s over {len(times)} plans")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

"""The Python package against the CLI (the same numbers for the same inputs and seed), the GIL released while
planning, and planning a data set: batch shards, resume, GNU parallel, Dask, the ACRONYM-layout HDF5 export."""
import json
import os
import shutil
import subprocess
import threading
import time

import numpy as np
import pytest

import graspkit as gk

CLI = os.environ["GRASPKIT_CLI"]
DATA = os.environ["GRASPKIT_TEST_DATA"]
BOTTLE = os.path.join(DATA, "ycb_006_mustard_bottle.obj")
BOWL = os.path.join(DATA, "tri_evo_bowl.obj")


def cli_json(*args):
    out = subprocess.run([CLI, *args, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.fixture(scope="module")
def bottle():
    return gk.read_mesh(BOTTLE)


def test_meshes_are_numpy_arrays_and_round_trip(bottle):
    assert bottle.vertices.dtype == np.float64 and bottle.vertices.shape[1] == 3
    assert bottle.triangles.dtype == np.int64 and bottle.triangles.shape[1] == 3
    again = gk.Mesh(bottle.vertices, bottle.triangles)
    assert gk.inspect(again)["volume"] == gk.inspect(bottle)["volume"]
    with pytest.raises(gk.Error, match="out of range"):
        gk.Mesh(bottle.vertices[:3], bottle.triangles)


def test_inspect_and_plan_equal_the_cli(bottle):
    assert gk.inspect(bottle)["volume"] == cli_json("inspect", BOTTLE)["volume"]
    mine = gk.plan(bottle, hand="barrett", seed=3, count=4)
    theirs = cli_json("plan", BOTTLE, "--hand", "barrett", "--seed", "3", "--count", "4")
    assert mine["candidates"] == theirs["candidates"]
    assert [g["quality"] for g in mine["grasps"]] == [g["quality"] for g in theirs["grasps"]]
    for g, h in zip(mine["grasps"], theirs["grasps"]):
        assert g["hand_pose"].shape == (4, 4) and g["hand_pose"].dtype == np.float64
        assert np.array_equal(g["hand_pose"], np.array(h["hand_pose"]))
        assert g["joints"] == h["joints"]


def test_handover_equals_the_cli(bottle):
    mine = gk.handover(bottle, robots=("ur5e", "ur5e"), seed=1)
    theirs = cli_json("handover", BOTTLE, "--robots", "ur5e,ur5e", "--seed", "1")
    assert mine["status"] == theirs["status"] == "ok"
    assert [g["quality"] for g in mine["grasps"]] == [g["quality"] for g in theirs["grasps"]]
    for g, h in zip(mine["grasps"], theirs["grasps"]):
        assert g["robot"]["flange_pose"].shape == (4, 4)
        assert np.array_equal(g["robot"]["flange_pose"], np.array(h["robot"]["flange_pose"]))
        assert g["robot"]["arm_joints"] == h["robot"]["arm_joints"]
    assert mine["pair"]["epsilon_both"] == theirs["pair"]["epsilon_both"]


def test_split_parts_are_closed_and_add_up(bottle):
    report = gk.inspect(bottle)
    below, above = gk.split(bottle, report["center_of_mass"], report["principal_axes"][0])
    parts = [gk.inspect(below), gk.inspect(above)]
    assert all(p["closed"] for p in parts)
    assert abs(parts[0]["volume"] + parts[1]["volume"] - report["volume"]) <= 1e-15


def test_quality_equals_the_cli(tmp_path):
    positions = np.array([[1.0, 0, 0], [-0.5, 0.866, 0], [-0.5, -0.866, 0]])
    contacts = [{"position": p.tolist(), "normal": p.tolist()} for p in positions]
    (tmp_path / "c.json").write_text(json.dumps({"contacts": contacts, "mu": 0.4}))
    theirs = cli_json("quality", str(tmp_path / "c.json"))
    mine = gk.quality(positions, positions, mu=0.4)
    assert {k: mine[k] for k in ("status", "force_closure", "epsilon")} == {k: theirs[k] for k in ("status", "force_closure", "epsilon")}


def test_errors_are_graspkit_errors_with_the_message(tmp_path):
    (tmp_path / "bad.obj").write_text("not a mesh\n")
    with pytest.raises(gk.Error, match="bad.obj"):
        gk.read_mesh(str(tmp_path / "bad.obj"))
    with pytest.raises(gk.Error, match="no_such_hand"):
        gk.plan(gk.read_mesh(BOTTLE), hand="no_such_hand")


def test_planning_releases_the_gil(bottle):
    # Another Python thread keeps running while plan() does: with the GIL held it could not run at all.
    ticks, stop = [0], []

    def tick():
        while not stop:
            ticks[0] += 1
            time.sleep(0.0005)

    t = threading.Thread(target=tick)
    t.start()
    time.sleep(0.01)
    before = ticks[0]
    gk.plan(bottle, hand="barrett", seed=1, count=5, threads=1, patience=0)  # every candidate: a long plan
    during = ticks[0] - before
    stop.append(1)
    t.join()
    assert during > 20
    # And two threads planning at once give the answers of one.
    results = [None, None]
    threads = [threading.Thread(target=lambda i=i: results.__setitem__(i, gk.plan(bottle, seed=2, count=3, threads=1)))
               for i in (0, 1)]
    [x.start() for x in threads]
    [x.join() for x in threads]
    alone = gk.plan(bottle, seed=2, count=3, threads=1)
    for r in results:
        assert [g["quality"] for g in r["grasps"]] == [g["quality"] for g in alone["grasps"]]


@pytest.fixture
def manifest(tmp_path):
    (tmp_path / "bad.obj").write_text("garbage\n")
    lines = [BOTTLE, "bad.obj", BOWL, "missing.obj mm", BOTTLE]
    (tmp_path / "manifest.txt").write_text("\n".join(lines) + "\n")
    return tmp_path / "manifest.txt"


def batch(manifest, out, *args):
    return subprocess.run([CLI, "batch", str(manifest), "-o", str(out), "--hand", "barrett", "--count", "3", *args],
                          capture_output=True, text=True)


def outputs(folder):
    return {int(n[:-5]): json.loads((folder / n).read_text()) for n in os.listdir(folder) if n[:-5].isdigit()}


def statuses(folder):
    lines = []
    for n in sorted(os.listdir(folder)):
        if n.startswith("status-"):
            lines += [json.loads(x) for x in (folder / n).read_text().splitlines()]
    return lines


def test_batch_shards_partition_the_manifest_and_resume(manifest, tmp_path):
    whole, sharded = tmp_path / "whole", tmp_path / "sharded"
    assert batch(manifest, whole).returncode == 1  # two bad lines
    assert sorted(outputs(whole)) == [0, 2, 4]
    by = {s["index"]: s for s in statuses(whole)}
    assert [by[k]["status"] for k in range(5)] == ["ok", "error", "ok", "error", "ok"]
    assert "missing.obj" in by[3]["error"]
    for i in (0, 1):
        batch(manifest, sharded, "--shard", "%d/2" % i)
    assert sorted(os.listdir(sharded)) == ["0.json", "2.json", "4.json", "status-0-of-2.jsonl", "status-1-of-2.jsonl"]
    assert sorted(s["index"] for s in statuses(sharded)) == [0, 1, 2, 3, 4]
    for k, result in outputs(sharded).items():
        assert result["grasps"] == outputs(whole)[k]["grasps"]
        assert result["mesh"] == outputs(whole)[k]["mesh"]
    # A rerun plans only what is missing; a finished file is left as it is.
    before = (sharded / "0.json").stat()
    (sharded / "2.json").unlink()
    os.remove(sharded / "status-0-of-2.jsonl")
    assert batch(manifest, sharded, "--shard", "0/2").returncode == 0
    lines = statuses(sharded)
    assert {s["index"]: s["status"] for s in lines if s["index"] % 2 == 0} == {0: "skipped", 2: "ok", 4: "skipped"}
    assert (sharded / "0.json").stat().st_mtime_ns == before.st_mtime_ns
    assert batch(manifest, tmp_path / "usage", "--shard", "2/2").returncode == 2


@pytest.mark.skipif(shutil.which("parallel") is None, reason="GNU parallel (Debian: parallel) is not installed")
def test_gnu_parallel_runs_the_shards(manifest, tmp_path):
    out = tmp_path / "parallel"
    command = [shutil.which("parallel"), "--will-cite", "--halt", "never", CLI, "batch", str(manifest), "-o", str(out),
               "--hand", "barrett", "--count", "3", "--shard", "{}/3", ":::", "0", "1", "2"]
    subprocess.run(command, capture_output=True, text=True)
    whole = tmp_path / "whole"
    batch(manifest, whole)
    assert {k: v["grasps"] for k, v in outputs(out).items()} == {k: v["grasps"] for k, v in outputs(whole).items()}
    assert sorted(os.listdir(out))[-3:] == ["status-0-of-3.jsonl", "status-1-of-3.jsonl", "status-2-of-3.jsonl"]


def test_dask_equals_the_batch(manifest, tmp_path):
    pytest.importorskip("distributed")
    out = tmp_path / "dask"
    run = subprocess.run(["python3" if not os.environ.get("GRASPKIT_PYTHON") else os.environ["GRASPKIT_PYTHON"], "-m",
                          "graspkit.dask", str(manifest), "-o", str(out), "--hand", "barrett", "--count", "3",
                          "--workers", "2"], capture_output=True, text=True, env=os.environ)
    assert run.returncode == 1, run.stderr[-2000:]
    whole = tmp_path / "whole"
    batch(manifest, whole)
    assert {k: v["grasps"] for k, v in outputs(out).items()} == {k: v["grasps"] for k, v in outputs(whole).items()}
    assert sorted(s["index"] for s in statuses(out)) == [0, 1, 2, 3, 4]


def test_export_writes_the_acronym_layout(manifest, tmp_path):
    h5py = pytest.importorskip("h5py")
    out = tmp_path / "whole"
    batch(manifest, out)
    plan = json.loads((out / "0.json").read_text())
    subprocess.run([CLI, "export", str(out / "0.json"), "--h5", str(tmp_path / "0.h5")], check=True)
    with h5py.File(tmp_path / "0.h5", "r") as f:
        transforms = f["grasps/transforms"][()]
        assert transforms.shape == (len(plan["grasps"]), 4, 4)
        assert np.array_equal(transforms, np.array([g["hand_pose"] for g in plan["grasps"]]))
        assert list(f["grasps/qualities/epsilon"][()]) == [g["quality"] for g in plan["grasps"]]
        names = f["grasps/joints"].attrs["names"]
        names = (names.decode() if isinstance(names, bytes) else str(names)).split(",")
        assert names == list(plan["grasps"][0]["joints"])
        assert f["grasps/joints"][0, 1] == plan["grasps"][0]["joints"][names[1]]
        assert f["object/file"][()].decode().endswith("ycb_006_mustard_bottle.obj")
        assert f["object/scale"][0] == 1.0


def test_physics_report_equals_the_cli_and_exports_its_verdicts(bottle, tmp_path):
    ours = gk.plan(bottle, hand="barrett", count=2, seed=3, physics="report", mjcf=str(tmp_path / "scenes"))
    theirs = cli_json("plan", BOTTLE, "--hand", "barrett", "--count", "2", "--seed", "3", "--physics", "report")
    assert ours["physics"]["mass"] == theirs["physics"]["mass"] > 0
    assert [g["physics"]["trials"] for g in ours["grasps"]] == [g["physics"]["trials"] for g in theirs["grasps"]]
    assert sorted(os.listdir(tmp_path / "scenes")) == ["grasp0.xml", "grasp1.xml"]
    h5py = pytest.importorskip("h5py")
    (tmp_path / "plan.json").write_text(json.dumps(theirs))
    subprocess.run([CLI, "export", str(tmp_path / "plan.json"), "--h5", str(tmp_path / "plan.h5")], check=True)
    with h5py.File(tmp_path / "plan.h5", "r") as f:
        assert list(f["grasps/qualities/physics_held"][()]) == [float(g["physics"]["held"]) for g in theirs["grasps"]]


def test_decompose_convex_holds_every_vertex():
    box = gk.Mesh(np.array([[x, y, z] for x in (0, 1) for y in (0, 2) for z in (0, 3)], dtype=float),
                  np.array([[0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3], [0, 4, 5], [0, 5, 1],
                            [2, 3, 7], [2, 7, 6], [0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5]]))
    assert gk.inspect(box)["volume"] == pytest.approx(6.0)
    out = gk.decompose_convex(box)
    assert len(out["parts"]) == 1 and out["max_concavity"] <= out["concavity_bound"]
    assert gk.inspect(out["parts"][0])["volume"] == pytest.approx(6.0)


def test_repair_decompose_hand_and_write_mesh_equal_the_cli(tmp_path):
    mug = os.path.join(DATA, "ycb_025_mug.obj")
    mesh = gk.read_mesh(mug)
    repaired, changed = gk.repair(mesh)
    cli = cli_json("repair", mug, "-o", str(tmp_path / "mug.off"))
    assert {k: v for k, v in changed.items() if k != "welded_vertices"} == \
        {k: v for k, v in cli["changed"].items() if k != "welded_vertices"}
    assert gk.inspect(repaired)["volume"] == cli["mesh"]["volume"]
    gk.write_mesh(str(tmp_path / "again.off"), repaired)
    assert gk.inspect(gk.read_mesh(str(tmp_path / "again.off")))["volume"] == cli["mesh"]["volume"]
    leaves = gk.decompose(mesh, depth=2, axes=(0, 1))
    cli = cli_json("decompose", mug, "--depth", "2", "--axes", "0,1", "-o", str(tmp_path / "parts"))
    assert [leaf["path"] for leaf in leaves] == [c["path"] for c in cli["components"]]
    assert [leaf["volume"] for leaf in leaves] == [c["volume"] for c in cli["components"]]
    assert sum(leaf["volume"] for leaf in leaves) == pytest.approx(cli["input_volume"], rel=1e-12)
    assert gk.hand("barrett") == cli_json("hand", "barrett")
    with pytest.raises(gk.Error):
        gk.decompose(mesh, axes=(3,))


def test_export_equals_the_cli(bottle, tmp_path):
    h5py = pytest.importorskip("h5py")
    plan = cli_json("plan", BOTTLE, "--count", "2")
    (tmp_path / "plan.json").write_text(json.dumps(plan))
    gk.export(str(tmp_path / "plan.json"), str(tmp_path / "py.h5"))
    subprocess.run([CLI, "export", str(tmp_path / "plan.json"), "--h5", str(tmp_path / "cli.h5")], check=True)
    with h5py.File(tmp_path / "py.h5", "r") as a, h5py.File(tmp_path / "cli.h5", "r") as b:
        assert (a["grasps/transforms"][()] == b["grasps/transforms"][()]).all()
        assert (a["grasps/qualities/epsilon"][()] == b["grasps/qualities/epsilon"][()]).all()

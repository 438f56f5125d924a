"""Plans a manifest on a Dask distributed cluster: the per-mesh work of `graspkit batch`, the same files.

    python3 -m graspkit.dask MANIFEST -o DIR [--hand H | --robot R | --robots A,B] [--env M ...] [--seed S]
                             [--count N] [plan's other options] (--workers N | --scheduler ADDRESS)

--workers N starts a local cluster of N worker processes (one thread each); --scheduler joins a running one
(`dask-scheduler`, `dask-worker ADDRESS` on each machine; every worker needs graspkit and the meshes at the same
paths). Each mesh is written as DIR/<k>.json by a worker (atomically; an existing one is skipped, so a rerun
finishes the rest), and the client appends every status line to DIR/status-0-of-1.jsonl as results come in.
Exit 0 when every mesh ended ok or skipped, 1 when any ended in an error, 2 on a usage error.
"""
import argparse
import os
import sys

import graspkit


def _plan_line(manifest, index, output, options):
    import graspkit as gk  # on the worker
    return gk.batch_item(manifest, index, output, **options)


def _job_options(parser):
    """The options of `graspkit batch` that say what each mesh is planned with (graspkit.batch_item's)."""
    job = parser.add_argument_group("what each mesh is planned with (as for graspkit batch)")
    hand = job.add_mutually_exclusive_group()
    hand.add_argument("--hand", default="barrett")
    hand.add_argument("--robot")
    hand.add_argument("--robots", help="A,B: a hand-over per mesh")
    job.add_argument("--env", action="append", default=[], help="an environment mesh (repeatable)")
    job.add_argument("--seed", type=int, default=1)
    job.add_argument("--count", type=int)
    job.add_argument("--threads", type=int, default=1,
                     help="threads per worker (default 1: the cluster is the parallelism)")
    job.add_argument("--mu", type=float, default=0.5)
    job.add_argument("--cone-edges", type=int, default=8)
    job.add_argument("--contact", choices=("auto", "hard", "soft"), default="auto")
    job.add_argument("--patience", type=int)
    job.add_argument("--hand-scale", type=float, default=1.0)
    job.add_argument("--height", type=float, default=0.0)
    job.add_argument("--package-path", action="append", default=[], dest="package_paths")
    job.add_argument("--hand-config", default="")
    job.add_argument("--physics", choices=("report", "filter"), default="")
    job.add_argument("--density", type=float, default=500.0)
    job.add_argument("--mjcf", default="")


def _batch_item_options(known):
    options = {k: getattr(known, k) for k in ("hand", "robot", "seed", "count", "threads", "mu", "cone_edges",
                                               "contact", "patience", "hand_scale", "height", "package_paths",
                                               "hand_config", "physics", "density", "mjcf")}
    options["env"] = tuple(known.env)
    if known.robots:
        options["robots"] = known.robots.split(",")
    return options


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m graspkit.dask", description=__doc__.split("\n\n")[0])
    parser.add_argument("manifest")
    parser.add_argument("-o", "--output", required=True)
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--workers", type=int, help="start a local cluster of this many worker processes")
    where.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786)")
    _job_options(parser)
    known = parser.parse_args(argv)
    if known.workers is not None and known.workers < 1:
        parser.error("--workers must be at least 1")
    try:
        entries = graspkit.read_manifest(known.manifest)
        graspkit.batch_item  # the options are checked on the first line below, before any cluster starts
    except graspkit.Error as e:
        print("graspkit.dask: error: %s" % e, file=sys.stderr)
        return 2
    manifest = os.path.abspath(known.manifest)
    output = os.path.abspath(known.output)
    os.makedirs(output, exist_ok=True)
    options = _batch_item_options(known)

    from dask.distributed import Client, LocalCluster, as_completed
    if known.workers is not None:
        cluster = LocalCluster(n_workers=known.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    else:
        cluster = None
        client = Client(known.scheduler)
    status = graspkit.status_file(output, 0, 1)
    failed = 0
    try:
        futures = [client.submit(_plan_line, manifest, k, output, options, pure=False) for k in range(len(entries))]
        for future in as_completed(futures):
            try:
                line = future.result()
            except graspkit.Error as e:  # an error in the options (a robot that is not one): the same for every line
                print("graspkit.dask: error: %s" % e, file=sys.stderr)
                return 2
            graspkit.append_status(status, line)
            failed += line["status"] == "error"
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print("%d meshes, %d errors (%s)" % (len(entries), failed, status))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

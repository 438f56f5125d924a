"""Plans a manifest on a Dask distributed cluster: the per-mesh work of `graspkit batch`, the same files.

    python3 -m graspkit.dask MANIFEST -o DIR [batch options: --hand H, --robot R, --robots A,B, --env M, --seed S,
                                             --count N, ...] (--workers N | --scheduler ADDRESS)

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


def _plan_line(manifest, index, output, args):
    import graspkit as gk  # on the worker
    return gk.batch_item(manifest, index, output, args)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m graspkit.dask", description=__doc__.split("\n\n")[0])
    parser.add_argument("manifest")
    parser.add_argument("-o", "--output", required=True)
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--workers", type=int, help="start a local cluster of this many worker processes")
    where.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786)")
    known, batch_args = parser.parse_known_args(argv)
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
    if "--threads" not in batch_args:
        batch_args = batch_args + ["--threads", "1"]  # one thread per worker process: the cluster is the parallelism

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
        futures = [client.submit(_plan_line, manifest, k, output, batch_args, pure=False) for k in range(len(entries))]
        for future in as_completed(futures):
            try:
                line = future.result()
            except graspkit.Error as e:  # a usage error in the batch options: the same for every line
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

#!/usr/bin/env python3
"""A sweep cut into shards, each run by a worker process, merged back with quadturn's checks.

The engines Python labs use all take the same call: ``executor.submit(fn, *args, **kwargs)``
returning a future. ``quadturn.sweep(..., shards=N, executor=E)`` submits one
``sweep(..., shard=(k, N))`` per shard to E and merges the N results with ``quadturn.merge``,
which refuses a missing, repeated, truncated or foreign shard; the result is byte for byte the
unsharded sweep's. Here E is:

- ``concurrent.futures.ProcessPoolExecutor`` with the ``spawn`` start method (safe with any
  library's threads, and what macOS and Windows use; quadturn is also safe under ``fork``), and
- ``dask.distributed.Client`` when dask is installed (``pip install "dask[distributed]"``;
  ``Client("tcp://scheduler:8786")`` for a cluster's scheduler instead of a local one).

Ray takes the same call through a small adapter (not tried here: Ray is not installed on this
project's machines)::

    class RayExecutor:
        def submit(self, fn, *args, **kwargs):
            ref = ray.remote(fn).remote(*args, **kwargs)
            return types.SimpleNamespace(result=lambda: ray.get(ref))

    python examples/python/shards.py [--grid N] [--shards K] [--workers W]
"""

import argparse
import concurrent.futures
import multiprocessing
import time

import quadturn


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--grid", type=int, default=20, help="propulsion and intensity values (default 20)")
    parser.add_argument("--shards", type=int, default=4, help="shards (default 4)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    args = parser.parse_args(argv)
    grid = dict(strategy="lateral_force", propulsion=(34, 1350, args.grid), intensity=(0, 500, args.grid), axial_shift=1)

    start = time.perf_counter()
    with concurrent.futures.ProcessPoolExecutor(args.workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        result = quadturn.sweep(**grid, shards=args.shards, executor=pool)
    print(f"process pool: {result.n_cells} cells in {args.shards} shards, {int(result['stable'].sum())} stable, {time.perf_counter() - start:.1f} s")

    # The same, shard by shard, as one would on machines that share nothing but files: each
    # shard's to_csv(path) is what `quadturn sweep --shard K/N --out path` writes.
    parts = [quadturn.sweep(**grid, shard=(k, args.shards)) for k in range(1, args.shards + 1)]
    assert quadturn.merge(parts).to_csv() == result.to_csv()

    try:
        import distributed
    except ImportError:
        print("dask: not installed (pip install 'dask[distributed]'), skipped")
        return
    start = time.perf_counter()
    with distributed.Client(n_workers=args.workers, threads_per_worker=1, dashboard_address=None) as client:
        on_dask = quadturn.sweep(**grid, shards=args.shards, executor=client)
    assert on_dask.to_csv() == result.to_csv()
    print(f"dask: the same {on_dask.n_cells} cells, {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()

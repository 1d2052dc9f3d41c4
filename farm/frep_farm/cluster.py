"""The Dask client: a running cluster's scheduler (--scheduler ADDRESS), or an embedded
LocalCluster of worker processes on this machine (the default)."""
import contextlib

from frep_farm.errors import EXIT_CLUSTER, FarmError


@contextlib.contextmanager
def dask_client(scheduler=None, workers=None, threads_per_worker=1, timeout=10):
    """Yields a distributed.Client; FarmError (exit 3) when the scheduler cannot be reached."""
    import distributed

    if scheduler:
        try:
            client = distributed.Client(scheduler, timeout=timeout)
        except (OSError, TimeoutError) as e:
            raise FarmError("cannot reach the Dask scheduler at %s: %s" % (scheduler, e),
                            EXIT_CLUSTER)
        with client:
            yield client
        return
    import os
    n = workers or max(1, os.cpu_count() or 1)
    # Processes, not threads: frep renders in its own process anyway, and a worker can be lost
    # without losing the others.
    with distributed.LocalCluster(n_workers=n, threads_per_worker=threads_per_worker,
                                  processes=True, dashboard_address=None,
                                  silence_logs=50) as cluster:
        with distributed.Client(cluster) as client:
            yield client


def progress_bar(total, desc):
    """tqdm's bar on stderr (a no-op object without tqdm)."""
    try:
        from tqdm import tqdm
        return tqdm(total=total, desc=desc, unit="task", leave=True)
    except ImportError:
        class Plain:
            def update(self, n=1):
                pass

            def close(self):
                pass
        return Plain()

"""Thread count of the compiled kernels, tied to the job that runs them.

A Snakemake rule that runs the numba simulator declares ``threads:``; its script calls
:func:`use_threads` with ``snakemake.threads`` before simulating, so two jobs on ``--cores 2``
each run on their own share of the CPUs instead of both starting one thread per core.
The job's threads go to numba's loops over the batch's lanes, not to the BLAS: Snakemake hands a job's
thread count to OpenBLAS as well (``OPENBLAS_NUM_THREADS``), and on the few-state matrices of these jobs
(Riccati and Lyapunov solves of the parent laws, 4 x 4 to 6 x 6) a second BLAS thread only waits and spins;
measured side by side, the semi-active design job takes about a fifth less CPU with the BLAS on one thread.
"""

__all__ = ["use_threads"]


def use_threads(count: int) -> int:
    """Run numba's parallel loops on ``count`` threads (at most as many as numba started with), the BLAS on one.

    Parameters
    ----------
    count : int
        Threads the job was given (``snakemake.threads``); at least 1.

    Returns
    -------
    int
        The thread count of numba's loops now in use.
    """
    import numba  # imported here: reading this module's name costs nothing where no kernel runs
    from threadpoolctl import threadpool_limits

    count = max(1, min(int(count), numba.config.NUMBA_NUM_THREADS))
    numba.set_num_threads(count)
    # kept for the rest of the process (not a context): every later small solve of the job runs on one thread
    threadpool_limits(limits=1, user_api="blas")
    return count

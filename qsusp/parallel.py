"""Thread count of the compiled kernels, tied to the job that runs them.

A Snakemake rule that runs the numba simulator declares ``threads:``; its script calls
:func:`use_threads` with ``snakemake.threads`` before simulating, so two jobs on ``--cores 2``
each run on their own share of the CPUs instead of both starting one thread per core.
"""

__all__ = ["use_threads"]


def use_threads(count: int) -> int:
    """Run numba's parallel loops on ``count`` threads (at most as many as numba started with).

    Parameters
    ----------
    count : int
        Threads the job was given (``snakemake.threads``); at least 1.

    Returns
    -------
    int
        The thread count now in use.
    """
    import numba  # imported here: reading this module's name costs nothing where no kernel runs

    count = max(1, min(int(count), numba.config.NUMBA_NUM_THREADS))
    numba.set_num_threads(count)
    return count

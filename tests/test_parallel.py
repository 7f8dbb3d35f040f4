"""use_threads gives a job's threads to numba's loops and keeps the BLAS on one thread."""

import os
import subprocess
import sys


def test_use_threads_puts_numba_on_the_jobs_threads_and_the_blas_on_one():
    code = ("import numba, numpy, scipy.linalg; from threadpoolctl import threadpool_info; "
            "from qsusp.parallel import use_threads; n = use_threads(2); "
            "print(n, numba.get_num_threads(), sorted({i['num_threads'] for i in threadpool_info() "
            "if i['user_api'] == 'blas'}))")
    # as Snakemake starts a job of two threads
    env = dict(os.environ, OPENBLAS_NUM_THREADS="2", NUMBA_NUM_THREADS="2")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env).stdout
    assert out.split() == ["2", "2", "[1]"]

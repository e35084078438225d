"""What the trial farm is measured against (docs/CLUSTER.md "Measured"): a Python user's master-worker
evaluation, DEAP's ``toolbox.register("map", executor.map)`` over mpi4py.futures, reduced to its transport.
Each task sends one genome-sized text (~1.3 KB, an evolved genome's XML) and gets back a score-sized one
(~0.6 KB), through MPIPoolExecutor.map with chunksize 1 (one individual per task, as toolbox.map does), and
the task itself does nothing, so the time per task is the executor's overhead per genome.

    mpirun --allow-run-as-root --oversubscribe -np 3 python3 -m mpi4py.futures bench/mpi4py_futures_anchor.py

(Debian package python3-mpi4py.) Prints the microseconds per task with -np - 1 workers.
"""
import time

from mpi4py import MPI
from mpi4py.futures import MPIPoolExecutor

JOB = "g" * 1300
SCORE = "s" * 600
TASKS = 20000


def evaluate(job):
    return SCORE


def main():
    with MPIPoolExecutor() as executor:
        list(executor.map(evaluate, [JOB] * 200))  # start-up and first contact out of the timing
        start = time.perf_counter()
        results = list(executor.map(evaluate, [JOB] * TASKS, chunksize=1))
        seconds = time.perf_counter() - start
        assert len(results) == TASKS
        print(f"mpi4py.futures: {MPI.COMM_WORLD.Get_size() - 1} workers, {TASKS} tasks of {len(JOB)} bytes out / {len(SCORE)} back: {1e6 * seconds / TASKS:.0f} us per task")


if __name__ == "__main__":
    main()

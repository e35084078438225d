"""The bare MPI transport under the trial farm (docs/CLUSTER.md "The farm: measured"): the round trip of a
job-sized message out (800 bytes) and an outcome-sized one back (512 bytes) between two ranks, without
pickling (mpi4py's buffer Send/Recv).

    mpirun --allow-run-as-root -np 2 python3 bench/mpi_pingpong.py        (Debian package python3-mpi4py)
"""
import time

from mpi4py import MPI

OUT, BACK, ROUNDS = bytearray(800), bytearray(512), 20000


def main():
    comm = MPI.COMM_WORLD
    rank = comm.Get_rank()
    for rounds in (1000, ROUNDS):  # the first pass warms up, the second is timed
        comm.Barrier()
        start = time.perf_counter()
        for _ in range(rounds):
            if rank == 0:
                comm.Send(OUT, 1)
                comm.Recv(BACK, 1)
            elif rank == 1:
                comm.Recv(OUT, 0)
                comm.Send(BACK, 0)
        seconds = time.perf_counter() - start
    if rank == 0:
        print(f"MPI ping-pong {len(OUT)} B out / {len(BACK)} B back: {1e6 * seconds / ROUNDS:.1f} us per round trip")


if __name__ == "__main__":
    main()

"""Tests bench/project_farm.py: the bounds of one generation's batch on P slots (the mean load, at least one
job; plus the longest job at most), rank 0's serial time per generation, and which runs it reads
(a ctest, scripts.project_farm)."""
import argparse
import importlib.util
import os
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
spec = importlib.util.spec_from_file_location("project_farm", os.path.join(ROOT, "bench", "project_farm.py"))
project_farm = importlib.util.module_from_spec(spec)
spec.loader.exec_module(project_farm)


def history(path, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("generation,evaluations,seconds\n")
        for g, (jobs, seconds) in enumerate(rows):
            f.write(f"{g},{jobs},{seconds}\n")


def options(**kw):
    a = dict(cores_then=2.0, occupancy=1.0, serial=0.0, longest=3.0)
    a.update(kw)
    return argparse.Namespace(**a)


class ProjectFarmTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        # 100 jobs in 50 s on 2 cores: 100 core-seconds, a mean job of 1 s.
        self.run = os.path.join(self.dir, "sidewinding", "runs", "run_01", "history.csv")
        history(self.run, [(100, 50.0)])

    def test_a_batch_lies_between_the_mean_load_and_the_mean_load_plus_the_longest_job(self):
        self.assertEqual(project_farm.project([self.run], 10, options()), (10.0, 13.0))

    def test_a_batch_takes_at_least_one_job_however_many_slots(self):
        low, high = project_farm.project([self.run], 1000, options())
        self.assertEqual(low, 1.0)
        self.assertAlmostEqual(high, 3.1)

    def test_occupancy_and_rank_0s_serial_time_lengthen_every_generation(self):
        history(self.run, [(100, 50.0), (0, 1.0)])  # a generation of cache hits only: the serial time alone
        low, high = project_farm.project([self.run], 10, options(occupancy=0.5, serial=0.25))
        self.assertEqual((low, high), (20.5, 23.5))

    def test_the_38_runs_are_the_campaigns_sections_with_forwards_first_four(self):
        for section in ("forward", "tunnel"):
            for i in range(1, 6):
                history(os.path.join(self.dir, section, "runs", f"run_{i:02d}", "history.csv"), [(1, 1.0)])
        history(os.path.join(self.dir, "adaptation", "k1", "run_01", "history.csv"), [(1, 1.0)])
        table1, all38 = project_farm.runs(self.dir)
        self.assertEqual(table1, [self.run])
        self.assertEqual(len(all38), 1 + 1 + 4 + 5)


if __name__ == "__main__":
    unittest.main()

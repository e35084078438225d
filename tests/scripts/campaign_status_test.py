"""Tests scripts/campaign_status.py: the status row of a finished and of an unfinished run, the population
census it keeps for runs whose checkpoint is not committed, and its error (a ctest, scripts.campaign_status)."""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "campaign_status.py")
WAVE = "<genome><GenH><sin><segment_ID/></sin></GenH><GenV><time/></GenV></genome>"
ARC = "<genome><GenH><sin><time/></sin></GenH><GenV><time/></GenV></genome>"


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def write_run(d, bests, seconds, best, genome, stopped=None, population=None):
    lines = ["generation,best,seconds"] + [f"{g},{b},{s}" for g, (b, s) in enumerate(zip(bests, seconds))]
    write(os.path.join(d, "history.csv"), "\n".join(lines) + "\n")
    write(os.path.join(d, "best.json"), json.dumps(best))
    write(os.path.join(d, "best.xml"), genome)
    if stopped:
        write(os.path.join(d, "stopped.json"), json.dumps({"stop": stopped, "generation": len(bests) - 1}))
    if population is not None:
        write(os.path.join(d, "checkpoint.json"), json.dumps({"generation": len(bests) - 1, "population": population}))


def status(root):
    return subprocess.run([sys.executable, SCRIPT, root], capture_output=True, text=True)


class CampaignStatus(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix="campaign_status_test_")
        write_run(os.path.join(self.root, "sidewinding", "runs", "run_01"), [10, 50], [60, 120],
                  {"fitness": 50.0, "generation": 1, "heading_deg": 75.25, "velocity": 0.5},
                  WAVE, stopped="generation limit 30 reached", population=[WAVE, ARC, ARC, WAVE])
        write_run(os.path.join(self.root, "adaptation", "k1", "run_02"), [7.5], [30],
                  {"fitness": 7.5, "generation": 0, "heading_deg": 12.0, "velocity": 0.125}, ARC,
                  population=[ARC, ARC, ARC, WAVE])
        os.makedirs(os.path.join(self.root, "tunnel", "runs", "run_01"))  # started, no generation yet

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_one_row_per_run_with_a_generation_finished_or_not(self):
        done = status(self.root)
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = done.stdout.splitlines()
        self.assertEqual(len(rows), 4, done.stdout)  # header, rule, two runs; the tunnel run has no row yet
        self.assertEqual(rows[2], "| adaptation k1 | run_02 | 7.50 (generation 0) | 12.0° | 0.125 | unfinished: "
                                  "generations 0–0 done (checkpoint committed) | 0 min | no | 75 % |")
        self.assertEqual(rows[3], "| sidewinding | run_01 | 50.00 (generation 1) | 75.2° | 0.500 | "
                                  "generation limit 30 reached | 3 min | yes | 50 % |")

    def test_the_census_keeps_the_population_figure_once_the_checkpoint_is_gone(self):
        self.assertEqual(status(self.root).returncode, 0)
        with open(os.path.join(self.root, "population_census.csv")) as f:
            census = {row["run"]: row for row in csv.DictReader(f)}
        self.assertEqual(census["sidewinding/run_01"],
                         {"run": "sidewinding/run_01", "generation": "1", "without_segment_id": "2", "population": "4"})
        self.assertEqual(census["adaptation/k1/run_02"]["without_segment_id"], "3")
        # scripts/commit_campaign.sh does not commit a finished run's checkpoint: a fresh clone has none.
        os.remove(os.path.join(self.root, "sidewinding", "runs", "run_01", "checkpoint.json"))
        done = status(self.root)
        self.assertTrue(done.stdout.splitlines()[3].endswith("| yes | 50 % |"), done.stdout)

    def test_a_missing_directory_is_one_error_line_and_exit_status_2(self):
        missing = os.path.join(self.root, "missing")
        done = status(missing)
        self.assertEqual(done.returncode, 2)
        self.assertEqual(done.stderr, f"campaign_status: {missing}: no such directory\n")
        self.assertEqual(done.stdout, "")


if __name__ == "__main__":
    unittest.main()

"""Tests bench/compare_gp.py: the curves it reads from each kind of directory, the figures of its table and its
plot, and its errors (a ctest, scripts.compare_gp; docs/RESULTS.md "GP against the human design")."""
import csv
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "bench", "compare_gp.py")
spec = importlib.util.spec_from_file_location("compare_gp", SCRIPT)
compare_gp = importlib.util.module_from_spec(spec)
spec.loader.exec_module(compare_gp)

HISTORY_FIELDS = ["generation", "best", "evaluations", "cache_hits"]


def write_csv(path, fields, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)


def history(bests, evaluations):
    return [{"generation": g, "best": b, "evaluations": e, "cache_hits": 0}
            for g, (b, e) in enumerate(zip(bests, evaluations))]


def run(args):
    return subprocess.run([sys.executable, SCRIPT] + args, capture_output=True, text=True)


class Curves(unittest.TestCase):
    def test_a_history_becomes_the_best_so_far_against_the_cumulative_trials(self):
        # A generation whose best is below the best so far (a fitness re-measured lower) does not lower it.
        points = compare_gp.curve(history([10, 30, 20, 40], [200, 150, 175, 100]))
        self.assertEqual(points, [(200, 10.0), (350, 30.0), (525, 30.0), (625, 40.0)])

    def test_the_best_at_a_trial_count_is_the_last_point_not_beyond_it(self):
        points = [(200, 10.0), (350, 30.0), (625, 40.0)]
        self.assertEqual(compare_gp.best_at(points, 199), 0.0)
        self.assertEqual(compare_gp.best_at(points, 200), 10.0)
        self.assertEqual(compare_gp.best_at(points, 624), 30.0)
        self.assertEqual(compare_gp.best_at(points, 10**6), 40.0)

    def test_the_trials_to_reach_a_level_are_the_first_point_at_or_above_it(self):
        points = [(200, 10.0), (350, 30.0), (625, 40.0)]
        self.assertEqual(compare_gp.trials_to_reach(points, 30.0), 350)
        self.assertEqual(compare_gp.trials_to_reach(points, 35.0), 625)
        self.assertIsNone(compare_gp.trials_to_reach(points, 41.0))

    def test_the_mean_curve_holds_a_stopped_runs_last_best_and_keeps_only_its_steps(self):
        a = {"curve": [(100, 10.0), (200, 10.0), (300, 50.0)]}
        b = {"curve": [(100, 30.0), (150, 40.0)]}  # stopped at 150 trials: holds 40 to the end
        self.assertEqual(compare_gp.mean_curve([a, b]), [(100, 20.0), (150, 25.0), (300, 45.0)])

    def test_the_mean_curve_counts_a_run_as_zero_before_its_first_generation_ends(self):
        a = {"curve": [(100, 10.0)]}
        b = {"curve": [(200, 30.0)]}
        self.assertEqual(compare_gp.mean_curve([a, b]), [(100, 5.0), (200, 20.0)])


class Directories(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="compare_gp_test_")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def experiment(self, name, finished=True):
        """A sidewinding experiment of two runs: finished (runs.csv) or in progress (run 2 unfinished)."""
        root = os.path.join(self.dir, name)
        write_csv(os.path.join(root, "runs", "run_01", "history.csv"), HISTORY_FIELDS,
                  history([10, 60], [200, 180]))
        write_csv(os.path.join(root, "runs", "run_02", "history.csv"), HISTORY_FIELDS,
                  history([20, 20, 100], [200, 190, 170]))
        with open(os.path.join(root, "runs", "run_01", "best.json"), "w") as f:
            json.dump({"fitness": 60.0, "heading_deg": 75.0}, f)
        with open(os.path.join(root, "runs", "run_01", "stopped.json"), "w") as f:
            json.dump({"stop": "generation limit 1 reached", "generation": 1}, f)
        if finished:
            write_csv(os.path.join(root, "runs.csv"),
                      ["run", "best_fitness", "fitness_fine_step", "sidewinding", "joint_spread_rad"],
                      [{"run": "runs/run_01", "best_fitness": 60, "fitness_fine_step": 54, "sidewinding": "yes",
                        "joint_spread_rad": 0.4},
                       {"run": "runs/run_02", "best_fitness": 100, "fitness_fine_step": 90, "sidewinding": "yes",
                        "joint_spread_rad": 0.01}])
        return root

    def optimizer(self, name):
        root = os.path.join(self.dir, name)
        write_csv(os.path.join(root, "optimizer_seeds.csv"), ["seed", "best_fitness", "fitness_fine_step", "heading_deg"],
                  [{"seed": 1, "best_fitness": 150, "fitness_fine_step": 140, "heading_deg": 80},
                   {"seed": 2, "best_fitness": 130, "fitness_fine_step": 120, "heading_deg": 20}])
        write_csv(os.path.join(root, "optimizer_curve.csv"), ["seed", "trial", "best_so_far"],
                  [{"seed": s, "trial": t, "best_so_far": b}
                   for s, curve in ((1, [100, 100, 150]), (2, [90, 130, 130])) for t, b in enumerate(curve, 1)])
        return root

    def test_a_finished_experiment_gives_each_runs_best_fine_step_wave_and_curve(self):
        runs = compare_gp.load(self.experiment("gp"))
        self.assertEqual([r["best"] for r in runs], [60.0, 100.0])
        self.assertEqual([r["fine"] for r in runs], [54.0, 90.0])
        self.assertEqual([r["wave"] for r in runs], [True, False])  # run 2 sideways but a rolling arc
        self.assertEqual(runs[1]["curve"], [(200, 20.0), (390, 20.0), (560, 100.0)])

    def test_an_experiment_in_progress_gives_only_its_finished_runs_without_a_fine_step(self):
        runs = compare_gp.load(self.experiment("gp", finished=False))
        self.assertEqual(len(runs), 1)
        self.assertEqual((runs[0]["best"], runs[0]["fine"], runs[0]["wave"], runs[0]["sidewinds"]),
                         (60.0, None, None, True))

    def test_an_optimizer_directory_gives_each_seed_as_a_run_with_its_trials_one_by_one(self):
        runs = compare_gp.load(self.optimizer("opt"))
        self.assertEqual([r["best"] for r in runs], [150.0, 130.0])
        self.assertEqual([r["sidewinds"] for r in runs], [True, False])
        self.assertEqual(runs[1]["curve"], [(1, 90.0), (2, 130.0), (3, 130.0)])

    def test_the_table_compares_at_the_fewest_trials_unless_told(self):
        done = run([f"gp={self.experiment('gp')}", f"opt={self.optimizer('opt')}"])
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("| best so far at 3 trials |", done.stdout.splitlines()[0])  # the optimizer's 3 trials

    def test_the_table_gives_each_configurations_figures_and_who_reached_the_level(self):
        done = run(["--at", "400", "--level", "100", f"gp={self.experiment('gp')}", f"opt={self.optimizer('opt')}"])
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = done.stdout.splitlines()
        self.assertTrue(rows[0].endswith("| best so far at 400 trials | trials to reach 100 |"), rows[0])
        # At 400 trials run 1 has 60 (after 380) and run 2 still 20 (its 100 comes at 560).
        self.assertEqual(rows[2], "| gp | 2 | 80.00 (60.00–100.00) | 72.00 (54.00–90.00) | 2/2 (1 / 1) |"
                                  " 470 (380–560) | 40.00 (20.00–60.00) | 560 (1/2 reached) |")
        self.assertEqual(rows[3], "| opt | 2 | 140.00 (130.00–150.00) | 130.00 (120.00–140.00) | 1/2 (1 / 0) |"
                                  " 3 (3–3) | 140.00 (130.00–150.00) | 2 (1–2) (2/2 reached) |")  # trials 1 and 2

    def test_directories_joined_by_commas_are_one_configuration_with_their_runs_pooled(self):
        done = run(["--at", "3", f"opt={self.optimizer('opt')},{self.optimizer('opt_more')}"])
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(done.stdout.splitlines()[2], "| opt | 4 | 140.00 (130.00–150.00) | 130.00 (120.00–140.00) |"
                                                      " 2/4 (2 / 0) | 3 (3–3) | 140.00 (130.00–150.00) |")

    def test_a_missing_directory_among_pooled_ones_is_named_in_the_error(self):
        done = run([f"opt={self.optimizer('opt')},{self.dir}/missing"])
        self.assertEqual(done.returncode, 2)
        self.assertTrue(done.stderr.startswith(f"compare_gp: {self.dir}/missing: "), done.stderr)
        self.assertEqual(done.stdout, "")

    def test_the_plot_draws_one_titled_curve_per_configuration(self):
        if shutil.which("gnuplot") is None:
            self.skipTest("gnuplot is not installed (Debian gnuplot-nox; scripts/setup.sh installs it)")
        svg = os.path.join(self.dir, "curves.svg")
        done = run(["--plot", svg, f"seed GP={self.experiment('gp')}", f"optimizer={self.optimizer('opt')}"])
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(svg) as f:
            text = f.read()
        self.assertIn("<svg", text)
        self.assertIn("seed GP (2 runs)", text)
        self.assertIn("optimizer (2 runs)", text)
        self.assertFalse(os.path.exists(svg + ".partial"))

    def test_a_plot_gnuplot_cannot_write_is_one_error_line_and_no_file(self):
        if shutil.which("gnuplot") is None:
            self.skipTest("gnuplot is not installed")
        svg = os.path.join(self.dir, "no_such_directory", "curves.svg")
        done = run(["--plot", svg, f"gp={self.experiment('gp')}"])
        self.assertEqual(done.returncode, 2)
        self.assertTrue(done.stderr.startswith(f"compare_gp: {svg}: gnuplot failed"), done.stderr)
        self.assertEqual(len(done.stderr.strip().splitlines()), 1, done.stderr)
        self.assertFalse(os.path.exists(os.path.dirname(svg)))

    def test_bad_arguments_are_one_error_line_and_exit_status_2(self):
        for args, message in ((["no_equals_sign"], "compare_gp: no_equals_sign: expected NAME=DIR"),
                              ([f"x={self.dir}/missing"], f"compare_gp: {self.dir}/missing: ")):
            done = run(args)
            self.assertEqual(done.returncode, 2, args)
            self.assertTrue(done.stderr.startswith(message), done.stderr)
            self.assertEqual(done.stdout, "")

    def test_an_experiment_with_no_finished_run_is_a_user_error(self):
        root = self.experiment("gp", finished=False)
        os.remove(os.path.join(root, "runs", "run_01", "stopped.json"))
        done = run([f"gp={root}"])
        self.assertEqual(done.returncode, 2)
        self.assertIn("no runs.csv and no finished run yet", done.stderr)


if __name__ == "__main__":
    unittest.main()

"""Tests bench/sensitivity.py's arithmetic on results written for it: the start of adaptation (the fittest
valid damaged gait against the fittest healthy one) and the tunnel's cells (the drop after it), a ctest (scripts.sensitivity). The study itself runs
the simulator (`snakebot eval`); these check what it makes of the results."""
import importlib.util
import os
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
spec = importlib.util.spec_from_file_location("sensitivity", os.path.join(ROOT, "bench", "sensitivity.py"))
sensitivity = importlib.util.module_from_spec(spec)
spec.loader.exec_module(sensitivity)


def result(fitness, velocity, valid=True):
    return {"fitness": fitness, "velocity": velocity, "valid": valid}


class DamagedStart(unittest.TestCase):
    healthy = {"a": result(80, 0.8), "b": result(60, 1.2), "c": result(90, 2.0, valid=False)}

    def test_the_fittest_valid_damaged_gait_is_set_against_the_fittest_valid_healthy_one(self):
        # The healthy reference is "a" (80, 0.8): "c" is fitter but invalid, "b" faster but less fit.
        damaged = {"a": result(20, 0.5), "b": result(40, 0.2), "c": result(70, 1.5, valid=False)}
        self.assertEqual(sensitivity.damaged_start(self.healthy, damaged), ("b", "50.0", "25.0", 1))

    def test_velocity_recovery_may_pass_100_percent(self):
        damaged = {"a": result(72, 1.0), "b": result(10, 0.1)}
        self.assertEqual(sensitivity.damaged_start(self.healthy, damaged), ("a", "90.0", "125.0", 0))

    def test_no_valid_damaged_gait_is_no_recovery(self):
        damaged = {"a": result(30, 0.9, valid=False), "b": result(30, 0.9, valid=False)}
        self.assertEqual(sensitivity.damaged_start(self.healthy, damaged), (None, "0.0", "0.0", 2))

    def test_no_valid_healthy_gait_has_no_reference(self):
        healthy = {"a": result(80, 0.8, valid=False)}
        self.assertEqual(sensitivity.damaged_start(healthy, {"a": result(30, 0.9)}), (None, "n/a", "n/a", 0))


def tunnel_result(extra, valid=True):
    return {"extra": extra, "valid": valid}


class TunnelCell(unittest.TestCase):
    def test_a_gait_that_left_through_the_end_shows_when_its_velocity_after_and_the_drop(self):
        r = tunnel_result({"tunnel_inside_velocity": 0.6, "tunnel_after_velocity": 0.3, "tunnel_exit_s": 2.25,
                           "tunnel_over_wall": 0.0})
        self.assertEqual(sensitivity.tunnel_cell(r), "0.600, left at 2.25 s, after 0.300 (after / inside 0.50)")

    def test_a_gait_over_a_wall_has_no_velocity_after_and_says_so(self):
        r = tunnel_result({"tunnel_inside_velocity": 0.679, "tunnel_over_wall": 1.0})
        self.assertEqual(sensitivity.tunnel_cell(r), "0.679 (over a wall)")

    def test_an_invalid_trial_is_marked(self):
        self.assertEqual(sensitivity.tunnel_cell(tunnel_result({}, valid=False)), "0.000 INVALID")


if __name__ == "__main__":
    unittest.main()

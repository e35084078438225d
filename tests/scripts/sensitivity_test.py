"""Tests bench/sensitivity.py's arithmetic on results written for it: the start of adaptation (the fittest
valid damaged gait against the fittest healthy one), a ctest (scripts.sensitivity). The study itself runs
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


if __name__ == "__main__":
    unittest.main()

"""Tests scripts/check_test_mirror.py on constructed trees (a missing mirror test, a wrong first line, the
exemptions and their mistakes), then holds this checkout to the rule (a ctest, scripts.check_test_mirror)."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "check_test_mirror.py")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import check_test_mirror  # noqa: E402


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


class Tree(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp()
        write(os.path.join(self.root, "src/core/files.cpp"), "int f();\n")
        write(os.path.join(self.root, "src/sim/ode/world.cpp"), "int w();\n")
        write(os.path.join(self.root, "tests/core/files_test.cpp"), "// Tests for core/files.cpp: reads.\n")
        write(os.path.join(self.root, "tests/sim/ode/world_test.cpp"), "// Tests for src/sim/ode/world.cpp.\n")

    def tearDown(self):
        shutil.rmtree(self.root)

    def problems(self):
        return check_test_mirror.problems(self.root)

    def test_a_tree_whose_tests_mirror_it_has_no_problem(self):
        self.assertEqual(self.problems(), [])

    def test_a_source_without_its_test_is_a_problem(self):
        write(os.path.join(self.root, "src/gp/breed.cpp"), "")
        self.assertEqual(len(self.problems()), 1)
        self.assertIn("src/gp/breed.cpp: no tests/gp/breed_test.cpp", self.problems()[0])

    def test_a_test_in_the_wrong_folder_is_not_its_mirror(self):
        os.remove(os.path.join(self.root, "tests/sim/ode/world_test.cpp"))
        write(os.path.join(self.root, "tests/sim/world_test.cpp"), "// Tests for src/sim/ode/world.cpp.\n")
        self.assertEqual(len(self.problems()), 1)
        self.assertIn("no tests/sim/ode/world_test.cpp", self.problems()[0])

    def test_a_first_line_that_names_another_file_is_a_problem(self):
        write(os.path.join(self.root, "tests/core/files_test.cpp"), "// Tests for core/config.cpp.\n")
        self.assertEqual(len(self.problems()), 1)
        self.assertIn("first line does not say it tests core/files.cpp", self.problems()[0])
        write(os.path.join(self.root, "tests/core/files_test.cpp"), "#include <gtest/gtest.h>\n")
        self.assertEqual(len(self.problems()), 1)

    def test_a_first_line_may_name_several_files(self):
        write(os.path.join(self.root, "tests/core/files_test.cpp"), "// Tests for core/files.cpp, core/x.cpp.\n")
        self.assertEqual(self.problems(), [])

    def test_an_exempt_source_needs_no_test(self):
        write(os.path.join(self.root, "src/cli/main.cpp"), "")
        write(os.path.join(self.root, "tests/mirror_exempt.txt"), "# glue\nsrc/cli/main.cpp   only wires\n")
        self.assertEqual(self.problems(), [])

    def test_an_exemption_without_a_reason_is_a_problem(self):
        write(os.path.join(self.root, "src/cli/main.cpp"), "")
        write(os.path.join(self.root, "tests/mirror_exempt.txt"), "src/cli/main.cpp  # no reason\n")
        found = self.problems()
        self.assertIn("tests/mirror_exempt.txt:1: src/cli/main.cpp has no reason", found)
        self.assertEqual(len(found), 2)  # and so it is not exempt

    def test_an_exemption_of_a_tested_or_missing_file_is_a_problem(self):
        write(os.path.join(self.root, "tests/mirror_exempt.txt"),
              "src/core/files.cpp  glue\nsrc/core/gone.cpp  glue\nsrc/core/gone.cpp  twice\n")
        found = self.problems()
        self.assertIn("tests/mirror_exempt.txt: src/core/files.cpp has its test tests/core/files_test.cpp: "
                      "take it off the list", found)
        self.assertIn("tests/mirror_exempt.txt: src/core/gone.cpp is not a src .cpp file", found)
        self.assertIn("tests/mirror_exempt.txt:3: src/core/gone.cpp is listed twice", found)
        self.assertEqual(len(found), 3)

    def test_the_script_exits_1_and_prints_each_problem(self):
        write(os.path.join(self.root, "src/gp/breed.cpp"), "")
        run = subprocess.run([sys.executable, SCRIPT, self.root], capture_output=True, text=True)
        self.assertEqual(run.returncode, 1)
        self.assertIn("src/gp/breed.cpp: no tests/gp/breed_test.cpp", run.stdout)
        os.remove(os.path.join(self.root, "src/gp/breed.cpp"))
        run = subprocess.run([sys.executable, SCRIPT, self.root], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stdout)
        self.assertIn("2 of 2 src .cpp files have their mirror test, 0 are exempt (0 pending); 0 problems", run.stderr)


class ThisCheckout(unittest.TestCase):
    def test_every_src_file_has_its_mirror_test_or_an_exemption(self):
        self.assertEqual(check_test_mirror.problems(ROOT), [])


if __name__ == "__main__":
    unittest.main()

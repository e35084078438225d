"""Every example of examples/ runs, at a tiny budget, and says what it found."""
import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples"


def run_example(name, *args, cwd=None):
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True, text=True,
                          env=os.environ, cwd=cwd, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout


def result(stdout):
    """The RESULT line's key=value pairs."""
    line = [l for l in stdout.splitlines() if l.startswith("RESULT ")][-1]
    return dict(re.findall(r"(\w+)=(\S+)", line))


def test_cma_es_on_the_serpenoid():
    out = result(run_example("cma_serpenoid.py", "--trials", 12, "--lambda", 6, "--set", "trial.steps=30"))
    assert int(out["trials"]) == 12 and float(out["best"]) > 0


def test_a_cpg_and_a_random_policy_drive_the_env():
    cpg = result(run_example("cpg_env.py", "--steps", 40))
    assert abs(float(cpg["return"]) - float(cpg["fitness"])) < 1e-9 and float(cpg["fitness"]) > 0
    rnd = result(run_example("cpg_env.py", "--policy", "random", "--steps", 20))
    assert abs(float(rnd["return"]) - float(rnd["fitness"])) < 1e-9


def test_the_peer_s_gp_on_evaluate_many():
    out = result(run_example("deap_gp_evaluate_many.py", 8, 1, 1, "--threads", 2, "--plain"))
    assert int(out["evals"]) >= 8 and float(out["evals_per_s"]) > 0


def test_the_figures(tmp_path):
    run_example("figures.py", SOURCE_DIR / "genomes" / "sidewinding.xml", "--out", tmp_path, "--steps", 40)
    assert sorted(p.name for p in tmp_path.glob("*.png")) == [
        "cs_around_cm.png", "ground_contacts.png", "joint_angles.png", "top_view.png"]

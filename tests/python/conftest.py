"""Shared by the tests of the Python module (python/, docs/PYTHON.md): the CLI they compare it with, and the
repository's files. CTest sets SNAKEBOT_BINARY, SNAKEBOT_SOURCE_DIR and PYTHONPATH=build/python (python/CMakeLists.txt)."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("SNAKEBOT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("SNAKEBOT_BINARY", str(SOURCE_DIR / "build" / "snakebot"))
GENOMES = sorted((SOURCE_DIR / "genomes").glob("*.xml"))
WORLDS = ["flat", "boxes", "burial", "rugged", "pen", "tunnel"]


def cli(*args, check=True):
    """`snakebot ARGS...`: (exit status, stdout, stderr)."""
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"snakebot {' '.join(map(str, args))}: {done.stderr}")
    return done.returncode, done.stdout, done.stderr


def cli_error(*args):
    """The CLI's one-line message for bad input, without its "snakebot: " prefix."""
    status, _, err = cli(*args, check=False)
    assert status == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("snakebot: "), err
    return lines[0][len("snakebot: "):]


def cli_eval_json(genome, *args):
    return json.loads(cli("eval", genome, "--json", *args)[1])


@pytest.fixture(scope="session")
def sidewinding():
    import snakebot

    return snakebot.Genome.from_file(str(SOURCE_DIR / "genomes" / "sidewinding.xml"))

"""Bad input from Python raises ValueError / OSError with the CLI's one-line message (README "Bad input")."""
import numpy as np
import pytest
import snakebot
from conftest import SOURCE_DIR, cli_error

GENOME = str(SOURCE_DIR / "genomes" / "sidewinding.xml")


def raised(kind, call):
    with pytest.raises(kind) as e:
        call()
    message = str(e.value)
    assert "\n" not in message
    return message


def test_an_unknown_key():
    ours = raised(ValueError, lambda: snakebot.Config().set("physics.subteps", 10))
    assert ours == cli_error("eval", GENOME, "--set", "physics.subteps=10")


def test_a_value_out_of_range_and_the_config_unchanged():
    config = snakebot.Config()
    ours = raised(ValueError, lambda: config.set("physics.substeps", 0))
    assert ours == cli_error("eval", GENOME, "--set", "physics.substeps=0")
    assert config.get("physics.substeps") == 5  # the refused override is not kept


def test_a_bad_world_damage_or_task():
    ours = raised(ValueError, lambda: snakebot.evaluate(snakebot.Genome.from_file(GENOME), world="moon"))
    assert ours == cli_error("eval", GENOME, "--world", "moon")
    ours = raised(ValueError, lambda: snakebot.SnakebotEnv(damage="k:99"))
    assert ours == cli_error("eval", GENOME, "--damage", "k:99")
    ours = raised(ValueError, lambda: snakebot.SnakebotEnv(task="swim"))
    assert ours == cli_error("eval", GENOME, "--task", "swim")


def test_bad_toml_text():
    ours = raised(ValueError, lambda: snakebot.Config.from_toml("[physics]\nsubsteps = \n", "mine.toml"))
    assert ours.startswith("mine.toml")


def test_a_bad_genome_file(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<genome><GenH><tan><time/></tan></GenH><GenV><time/></GenV></genome>\n")
    ours = raised(ValueError, lambda: snakebot.Genome.from_file(str(bad)))
    assert ours == cli_error("validate", str(bad))
    assert ours == raised(ValueError, lambda: snakebot.Genome.from_xml(bad.read_text(), str(bad)))


def test_a_missing_genome_or_config_file(tmp_path):
    missing = str(tmp_path / "none.xml")
    assert raised(OSError, lambda: snakebot.Genome.from_file(missing)) == cli_error("eval", missing)
    missing_config = str(tmp_path / "none.toml")
    ours = raised(OSError, lambda: snakebot.Config.from_file(missing_config))
    assert ours == cli_error("eval", GENOME, "--config", missing_config)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_non_finite_action(bad):
    env = snakebot.SnakebotEnv()
    env.reset()
    action = np.zeros(28)
    action[17] = bad
    message = raised(ValueError, lambda: env.step(action))
    assert message.startswith("action[17] (angle_v of joint 3): not a finite number")
    # Refused before the physics: the episode goes on from where it was.
    assert env.step(np.zeros(28))[4]["step"] == 1


@pytest.mark.parametrize("shape", [(27,), (29,), (2, 14), ()])
def test_a_wrongly_shaped_action(shape):
    env = snakebot.SnakebotEnv()
    env.reset()
    message = raised(ValueError, lambda: env.step(np.zeros(shape)))
    assert message.startswith("action: expected shape (28,), got (")
    assert raised(ValueError, lambda: env.step(["a"] * 28)).startswith("action: not an array of numbers")


def test_a_step_after_the_end_or_before_reset():
    env = snakebot.SnakebotEnv(config=snakebot.Config().set("trial.steps", 1).set("fitness.measure_from", 0.0))
    with pytest.raises(RuntimeError):
        env.step(np.zeros(28))
    env.reset()
    assert env.step(np.zeros(28))[3]  # truncated: the one step ran
    with pytest.raises(RuntimeError):
        env.step(np.zeros(28))


def test_not_a_genome_or_a_config():
    assert raised(ValueError, lambda: snakebot.evaluate("genomes/sidewinding.xml")).startswith("genome: expected")
    assert raised(ValueError, lambda: snakebot.evaluate(snakebot.Genome.from_file(GENOME), {})).startswith("config:")
    assert raised(ValueError, lambda: snakebot.Config().set("trial.steps", [1])).startswith("set:")

"""snakebot.Config and snakebot.Genome: the CLI's defaults, overrides, TOML and genome files."""
import snakebot
from conftest import SOURCE_DIR, cli


def test_the_defaults_are_the_cli_s():
    config = snakebot.Config()
    assert config.get("physics.substeps") == 5 and config.get("trial.steps") == 180
    assert config.get("world.name") == "flat" and config.get("fitness.task") == "any"


def test_set_chains_and_types_its_values():
    config = snakebot.Config().set("physics.substeps", 20).set("world.name", "boxes").set("fitness.measure_from", 0.0)
    assert config.get("physics.substeps") == 20 and config.get("world.name") == "boxes"
    assert config.get("fitness.measure_from") == 0.0


def test_toml_round_trip():
    config = snakebot.Config().set("physics.substeps", 20).set("damage.spec", "3,7")
    again = snakebot.Config.from_toml(config.to_toml())
    assert again.to_toml() == config.to_toml()
    assert snakebot.Config.from_toml("[physics]\nsubsteps = 7\n").get("physics.substeps") == 7


def test_a_copy_is_independent():
    config = snakebot.Config()
    copy = config.copy().set("trial.steps", 7)
    assert config.get("trial.steps") == 180 and copy.get("trial.steps") == 7


def test_a_config_file_is_read_as_the_cli_reads_it(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text("[trial]\nsteps = 12\n")
    assert snakebot.Config.from_file(path).get("trial.steps") == 12


def test_a_genome_file_and_its_xml(sidewinding):
    assert sidewinding.path.endswith("genomes/sidewinding.xml")
    again = snakebot.Genome.from_xml(sidewinding.to_xml())
    assert again == sidewinding
    angles = sidewinding.commanded_angles()
    assert angles.shape == (180, 28)
    # genomes/sidewinding.xml: GenH = 0.3 sin(0.2 t + 0.8 j), GenV = 0.3 cos(0.2 t + 0.8 j)
    assert abs(angles[5, 3] - 0.3 * __import__("math").sin(0.2 * 5 + 0.8 * 3)) < 1e-12
    assert abs(angles[5, 14 + 3] - 0.3 * __import__("math").cos(0.2 * 5 + 0.8 * 3)) < 1e-12


def test_the_serpenoid_genome_is_the_shipped_one_s_gait():
    # sin(x + pi/2) = cos(x): the shipped design is the serpenoid of phase pi/2, command for command.
    shipped = snakebot.Genome.from_file(str(SOURCE_DIR / "genomes" / "sidewinding.xml"))
    serpenoid = snakebot.Genome.serpenoid(0.3, 0.3, 0.2, 0.8, 3.141592653589793 / 2)
    assert abs(shipped.commanded_angles() - serpenoid.commanded_angles()).max() < 1e-12
    assert "<sin>" in serpenoid.to_xml() and "<Pi" in serpenoid.to_xml()

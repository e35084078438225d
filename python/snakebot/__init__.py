"""Snakebot from Python: the trials, genomes, configs and recordings of the C++ library the CLI links, and a
step-level environment with Gymnasium's API (docs/PYTHON.md).

Import it from the build tree with ``PYTHONPATH=build/python``. Every trial runs in the library (the
extension ``_snakebot``); this package only gives it Python's types. Bad input raises ``ValueError`` (or
``OSError`` for a file that cannot be read) with the CLI's one-line message.
"""
import json
import os
import tomllib

from . import _snakebot
from .env import SnakebotEnv

__all__ = ["Config", "Genome", "evaluate", "evaluate_many", "record", "serpenoid_box", "SnakebotEnv"]


def _toml_value(value):
    """A Python value as the TOML text of `--set section.key=VALUE`: strings always as strings."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)  # the shortest text that reads back as the same double ("nan", "inf" included)
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string
    raise ValueError(f"set: {type(value).__name__} is not a config value (bool, int, float or str)")


class Config:
    """The configuration of a trial: configs/default.toml's values (seed Tables 1-2), changed by TOML text or
    by set(); every change is checked as the CLI's --config and --set are, with the same messages."""

    def __init__(self, _source=None):
        self._source = _source if _source is not None else _snakebot._Config()

    @classmethod
    def from_toml(cls, text, where="<toml>"):
        """The defaults overlaid with TOML text; errors name it `where`."""
        return cls(_snakebot._Config.from_toml(text, where))

    @classmethod
    def from_file(cls, path):
        """As `--config PATH` (a run's config.toml is read as recorded)."""
        return cls(_snakebot._Config.from_file(os.fspath(path)))

    def set(self, key, value):
        """As `--set key=value`; returns self, so that calls chain."""
        self._source.set_override(f"{key}={_toml_value(value)}")
        return self

    def override(self, text):
        """Exactly `--set text` ("section.key=value", the value read as TOML or else as a bare word)."""
        self._source.set_override(text)
        return self

    def get(self, key):
        """The value of "section.key"."""
        section, _, name = key.partition(".")
        table = tomllib.loads(self.to_toml())
        if section not in table or name not in table[section]:
            raise ValueError(f"{key}: unknown key")
        return table[section][name]

    def to_toml(self):
        """Every value the config's engine reads, as a run's config.toml holds it."""
        return self._source.to_toml()

    def copy(self):
        return Config(self._source.copy())

    def __repr__(self):
        return f"<snakebot.Config world={self.get('world.name')!r} task={self.get('fitness.task')!r}>"


class Genome:
    """GenH and GenV (docs/GENOME.md), read and checked against schema/genome.xsd as the CLI reads them."""

    def __init__(self, _source):
        self._source = _source

    @classmethod
    def from_file(cls, path):
        return cls(_snakebot._Genome.from_file(os.fspath(path)))

    @classmethod
    def from_xml(cls, text, source="<xml>"):
        """From XML text; errors name it `source`."""
        return cls(_snakebot._Genome.from_xml(text, source))

    @classmethod
    def serpenoid(cls, amp_h, amp_v, omega_t, omega_s, phase):
        """The compound serpenoid GenH = amp_h sin(omega_t time + omega_s segment_ID), GenV = amp_v
        sin(omega_t time + omega_s segment_ID + phase), as `experiment serpenoid` writes it."""
        return cls(_snakebot._Genome.serpenoid(float(amp_h), float(amp_v), float(omega_t), float(omega_s), float(phase)))

    @property
    def path(self):
        """The file it was read from, or None."""
        return self._source.path

    def to_xml(self):
        return self._source.to_xml()

    def commanded_angles(self, config=None):
        """The desired angles it commands at every control step, (trial.steps, 28): angle_h of every joint,
        then angle_v, before the stops clamp them; what SnakebotEnv.step takes."""
        return _snakebot.commanded_angles(self._source, _config_source(config))

    def __eq__(self, other):
        return isinstance(other, Genome) and self._source == other._source

    def __repr__(self):
        return f"<snakebot.Genome {self.path or 'from XML'}>"


def _config_source(config):
    if config is None:
        return None
    if not isinstance(config, Config):
        raise ValueError(f"config: expected a snakebot.Config, not {type(config).__name__}")
    return config._source


def _genome_source(genome):
    if not isinstance(genome, Genome):
        raise ValueError(f"genome: expected a snakebot.Genome, not {type(genome).__name__}")
    return genome._source


def evaluate(genome, config=None, world=None, damage=None, task=None):
    """One trial of seed Fig. 2, scored: the object `snakebot eval GENOME --json` prints, as a dict.
    world, damage and task are the CLI's --world, --damage and --task."""
    return _snakebot.evaluate(_genome_source(genome), _config_source(config), world, damage, task)


def evaluate_many(genomes, config=None, threads=1, world=None, damage=None, task=None):
    """evaluate() of every genome, on `threads` threads without the GIL; the results, in order, do not
    depend on `threads`."""
    sources = [_genome_source(g) for g in genomes]
    return _snakebot.evaluate_many(sources, _config_source(config), int(threads), world, damage, task)


def record(genome, config=None, world=None, damage=None, task=None):
    """The trial of evaluate() recorded, as `snakebot replay` records it, in NumPy arrays over its frames
    (frame 0 = the start, then one per control step; F frames, S segments, J joints):
      time (F,) s; positions (F, S, 3); orientations (F, S, 4) w, x, y, z; angle_h, angle_v (F, J) rad;
      contacts (F, S) bool, touching the ground or an obstacle during the step; com (F, 3);
      result: evaluate()'s dict; control_hz; radius."""
    return _snakebot.record(_genome_source(genome), _config_source(config), world, damage, task)


def serpenoid_box(config=None):
    """The box the serpenoid optimizer searches (`experiment serpenoid --search optimizer`), as
    [(name, low, high)] in Genome.serpenoid's order: amp_h, amp_v, omega_t, omega_s, phase."""
    return _snakebot.serpenoid_box(_config_source(config))

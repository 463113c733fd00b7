"""Config files are checked against their schema: unknown keys, missing keys, types, ranges."""

import pytest

from cobra_common.yaml_config import ConfigError, integer, load, mapping_of, number, record

SCHEMA = record({"cell": number(0.0, exclusive_lo=True),
                 "terrains": mapping_of(record({"friction": number(0.0, 5.0), "octaves": integer(1, 10)}))},
                {"note": {"type": "string"}})


def test_a_good_file_passes(tmp_path):
    f = tmp_path / "w.yaml"
    f.write_text("cell: 0.1\nterrains:\n  T1: {friction: 1.0, octaves: 2}\n")
    assert load(f, SCHEMA)["terrains"]["T1"]["octaves"] == 2


@pytest.mark.parametrize("text, message", [
    ("cell: 0.1\nterrains: {T1: {friction: 1.0, octaves: 2, frction: 3}}", r"w.yaml: terrains.T1: unknown key 'frction'"),
    ("cell: 0.1\ncel: 2\nterrains: {}", r"w.yaml: top level: unknown key 'cel'"),
    ("terrains: {}", r"w.yaml: top level: missing key 'cell'"),
    ("cell: 0.1\nterrains: {T1: {friction: 9.0, octaves: 2}}", r"terrains.T1.friction: 9.0 is greater than"),
    ("cell: 0.1\nterrains: {T1: {friction: 1.0, octaves: two}}", r"terrains.T1.octaves: 'two' is not of type"),
    ("cell: [0.1\n", r"not valid YAML"),
])
def test_a_bad_file_is_an_error_that_names_the_key(tmp_path, text, message):
    f = tmp_path / "w.yaml"
    f.write_text(text)
    with pytest.raises(ConfigError, match=message):
        load(f, SCHEMA)


def test_a_missing_file_says_so(tmp_path):
    with pytest.raises(ConfigError, match="cannot read it"):
        load(tmp_path / "nope.yaml", SCHEMA)

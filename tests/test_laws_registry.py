"""The law registry (liggghts_inputs/physics/laws.py) is the one place a contact law is named: the config
schema's law names, the figures' styles, the deck headers, the laws' includes and the engine's
whitelist agree with it."""

from pathlib import Path

import yaml

from liggghts_inputs.physics import laws
from liggghts_inputs.runs.collision import LAWS, STOCK_LAWS

ROOT = Path(__file__).resolve().parent.parent


def test_the_schema_names_the_registry_s_laws():
    """The schema's one law type ($defs/law) lists the registry's laws, in its order; every other law
    list of the schema is a part of it (the single contact compares the two adhesive laws)."""
    schema = yaml.safe_load((ROOT / "config" / "schema.yaml").read_text())
    assert schema["$defs"]["law"]["enum"] == list(laws.NAMES)
    text = (ROOT / "config" / "schema.yaml").read_text()
    assert text.count("enum: [gaebler, hertz, hooke, thornton_ning]") == 1  # only in $defs/law

    def enums(node):
        if isinstance(node, dict):
            if "enum" in node and "gaebler" in node["enum"]:
                yield node["enum"]
            for v in node.values():
                yield from enums(v)
        elif isinstance(node, list):
            for v in node:
                yield from enums(v)

    for enum in enums(schema):
        assert set(enum) <= set(laws.NAMES), enum
        assert all(laws.LAWS[n].adhesion for n in enum) or enum == list(laws.NAMES)


def test_the_package_and_the_figures_take_the_laws_from_the_registry():
    from postprocess import comparison, figures

    assert LAWS == laws.NAMES and STOCK_LAWS == tuple(n for n in laws.NAMES if laws.LAWS[n].stock)
    assert set(figures.LAW_STYLE) == set(comparison.LAW_STYLE) == set(laws.NAMES)
    for name, law in laws.LAWS.items():
        assert comparison.LAW_STYLE[name]["label"] == law.label
        assert figures.LAW_STYLE[name]["marker"] == law.style["marker"]


def test_each_law_has_its_include_and_its_whitelist_lines():
    """laws/<name>.in says what the law is and sets its model; the whitelist compiles the registry's
    combinations and nothing else."""
    whitelist = (ROOT / "custom_contact" / "style_contact_model.whitelist").read_text().split("\n")
    lines = {line.strip() for line in whitelist if line.strip() and not line.startswith("#")}
    wanted = [line for law in laws.LAWS.values() for line in law.whitelist_lines()]
    assert sorted(wanted) == sorted(lines)
    for name, law in laws.LAWS.items():
        text = law.include.read_text()
        assert text.startswith("# Contact law:"), name
        assert f'"model {name} tangential' in text, name


def test_the_decks_point_to_the_registry_for_their_law():
    """A deck's header names where its ``law`` variable's values are listed, not a list of its own."""
    decks = sorted((ROOT / "liggghts_inputs").glob("in.*"))
    assert decks
    for deck in decks:
        header = [line for line in deck.read_text().splitlines() if "contact law include" in line]
        assert len(header) == 1, deck.name
        assert header[0].endswith("a law of liggghts_inputs/physics/laws.py"), header[0]

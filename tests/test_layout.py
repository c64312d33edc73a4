"""The layout shows the split: liggghts_inputs/ turns the config into runs and launches them,
postprocess/ reads what the runs wrote. The launching side never imports the analysis side."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module)
    return names


def test_the_launching_side_imports_nothing_from_the_analysis_side():
    modules = sorted((ROOT / "liggghts_inputs").rglob("*.py"))
    assert len(modules) >= 8
    offenders = {
        str(p.relative_to(ROOT)): sorted(n for n in _imports(p) if n.split(".")[0] == "postprocess") for p in modules
    }
    assert not {k: v for k, v in offenders.items() if v}, offenders


#: the simulation side's layers, in order: a module imports only from its own layer and those before it
LAYERS = ("physics", "beds", "engine", "runs", "config", "studies")


def _layer(module: str) -> int | None:
    parts = module.split(".")
    if parts[0] != "liggghts_inputs" or len(parts) < 2:
        return None
    return LAYERS.index(parts[1])


def _absolute_imports(path: Path) -> set[str]:
    """What ``path`` imports, relative imports resolved against its package."""
    package = ".".join(path.relative_to(ROOT).with_suffix("").parts[:-1])
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(up + ([node.module] if node.module else []))
            names.add(base)
            names.update(f"{base}.{a.name}" for a in node.names)
    return names


def test_no_module_imports_from_a_layer_above_its_own():
    """liggghts_inputs/ is in layers (physics, beds, engine, runs, config, studies): a bed knows
    nothing of the engine, a run nothing of a study. Every module is in a layer's folder (the config
    module is a layer of its own)."""
    offenders = {}
    for p in sorted((ROOT / "liggghts_inputs").rglob("*.py")):
        rel = p.relative_to(ROOT / "liggghts_inputs")
        if rel.parts == ("__init__.py",):
            continue
        own = LAYERS.index(rel.parts[0] if len(rel.parts) > 1 else rel.stem)
        above = sorted(
            m for m in _absolute_imports(p) if _layer(m) is not None and _layer(m) > own and m.count(".") >= 1
        )
        if above:
            offenders[str(rel)] = above
    assert not offenders, offenders


def test_each_package_names_its_modules():
    """Each package's docstring lists its modules (``:mod:`package.module```), no more and no fewer
    than the files of its folder."""
    import re

    packages = [ROOT / "liggghts_inputs", ROOT / "postprocess"]
    packages += sorted(d for d in (ROOT / "liggghts_inputs").iterdir() if (d / "__init__.py").is_file())
    for pkg in packages:
        dotted = ".".join(pkg.relative_to(ROOT).parts)
        doc = ast.get_docstring(ast.parse((pkg / "__init__.py").read_text())) or ""
        named = set(re.findall(rf":mod:`{re.escape(dotted)}\.(\w+)`", doc))
        files = {p.stem for p in pkg.glob("*.py") if p.name != "__init__.py"}
        files |= {d.name for d in pkg.iterdir() if (d / "__init__.py").is_file()}
        assert named == files, (dotted, sorted(named - files), sorted(files - named))


LAUNCHERS = {"run_deck", "simulate", "simulate_impact", "simulate_settling", "engine_command", "subprocess"}


def test_the_analysis_side_launches_no_engine():
    """postprocess/ reads run directories; it imports none of the launcher's entry points."""
    for p in sorted((ROOT / "postprocess").glob("*.py")):
        used = set()
        for node in ast.walk(ast.parse(p.read_text())):
            if isinstance(node, ast.ImportFrom):
                used.update(a.name for a in node.names)
            elif isinstance(node, ast.Import):
                used.update(a.name for a in node.names)
        assert not used & LAUNCHERS, (p.name, used & LAUNCHERS)


def test_the_config_page_is_the_schema():
    """config/README.md is generated from config/schema.yaml (tools/config_table.py): every key of
    the schema is in the table, and the page is what the generator writes today."""
    import subprocess
    import sys

    import yaml

    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "config_table.py"), "--check"], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    page = (ROOT / "config" / "README.md").read_text()
    for key in yaml.safe_load((ROOT / "config" / "schema.yaml").read_text())["properties"]:
        assert f"| `{key}` |" in page, key


def test_every_config_key_says_what_it_is_and_its_default():
    """Every key of config/schema.yaml has a description, and a default or is required (a map's
    entry and a list's item excepted: they have none of their own)."""
    from tools import config_table

    keys = config_table.keys()
    assert len(keys) > 150
    bare = [k for k, node, _ in keys if not node.get("description")]
    no_default = [k for k, node, required in keys if required is False and "default" not in node]
    assert not bare and not no_default, (bare, no_default)


def test_the_docs_cite_what_a_reader_can_open():
    """Every local link of the README and the docs pages points at a file of the repository."""
    import re

    pages = [
        ROOT / "README.md",
        ROOT / "bench" / "README.md",
        ROOT / "config" / "README.md",
        *sorted((ROOT / "docs").glob("*.md")),
    ]
    for page in pages:
        for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", page.read_text()):
            if target.startswith("http"):
                continue
            assert (page.parent / target).exists(), f"{page.relative_to(ROOT)}: link to {target}"


#: the sizes past which a class or a function needs a reason written beside it: a comment
#: "# long: <why>" in the comment block right above its ``class``/``def`` (or its decorators)
MAX_CLASS_LINES, MAX_FUNCTION_LINES = 150, 60
SIZED = ("liggghts_inputs", "postprocess", "tools", "bench", "rules")


def _long_without_reason(path: Path) -> list[str]:
    text = path.read_text()
    lines = text.splitlines()
    out = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.ClassDef):
            limit = MAX_CLASS_LINES
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            limit = MAX_FUNCTION_LINES
        else:
            continue
        size = node.end_lineno - node.lineno + 1
        first = min([node.lineno, *(d.lineno for d in node.decorator_list)])
        above, k = [], first - 2
        while k >= 0 and lines[k].strip().startswith("#"):  # the comment block right above it
            above.append(lines[k].strip())
            k -= 1
        if size > limit and not any(c.startswith("# long:") for c in above):
            out.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}: {size} lines (limit {limit})")
    return out


def test_every_long_class_and_function_says_why():
    """CONTRIBUTING.md: no class over 150 lines and no function over 60 without a reason beside it."""
    found = [hit for top in SIZED for p in sorted((ROOT / top).rglob("*.py")) for hit in _long_without_reason(p)]
    assert not found, "long without a '# long:' reason above it:\n" + "\n".join(found)

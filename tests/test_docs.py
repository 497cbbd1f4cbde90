"""`make docs`: the API reference builds from the docstrings without a warning, and each
LeafSystem's `.. pydrake_system::` block becomes its port diagram."""

from __future__ import annotations

import importlib
import importlib.util
import pkgutil
import re
from pathlib import Path

import pytest

import ttp_drake

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("build_api", ROOT / "docs" / "build_api.py")
build_api = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(build_api)

BLOCK = """Intro.

.. pydrake_system::

    name: Tokenizer
    input_ports:
    - detections
    - dishwasher.state
    output_ports:
    - observation

After.
"""


def test_a_system_block_becomes_a_port_diagram():
    out = build_api.render_system_blocks(BLOCK)
    assert "pydrake_system" not in out and out.startswith("Intro.") and out.rstrip().endswith("After.")
    rows = re.findall(r"<tr>(.*?)</tr>", out)
    assert len(rows) == 2  # one per port on the longer side
    assert '<td class="port in">detections</td>' in rows[0]
    assert '<td class="system" rowspan="2">Tokenizer</td>' in rows[0]
    assert '<td class="port out">observation</td>' in rows[0]
    assert '<td class="port in">dishwasher.state</td>' in rows[1] and "port out" not in rows[1]


@pytest.mark.parametrize("body, message", [
    ("    name: [oops\n", "not YAML"),
    ("    input_ports: [a]\n", "needs `name"),
    ("    name: S\n    inputs: [a]\n", "unknown keys ['inputs']"),
    ("    name: S\n    output_ports: a\n", "output_ports must be a list"),
])
def test_a_bad_system_block_names_the_problem(body, message):
    with pytest.raises(build_api.DocError, match=re.escape(message)):
        build_api.render_system_blocks(f".. pydrake_system::\n\n{body}", "ttp_drake.x")


@pytest.mark.slow
def test_api_reference_builds_without_warnings(tmp_path):
    assert build_api.build(tmp_path) == []
    modules = [m.name for m in pkgutil.walk_packages(ttp_drake.__path__, "ttp_drake.")]
    assert "ttp_drake.systems.tokenizer" in modules and len(modules) > 50
    for name in modules:
        assert (tmp_path / (name.replace(".", "/") + ".html")).is_file(), name
    page = (tmp_path / "ttp_drake/systems/tokenizer.html").read_text()
    diagram = re.search(r'<table class="pydrake-system">(.*?)</table>', page, re.S).group(1)
    for port in ("detections", "dishwasher.state", "timestep", "observation", "pick_tokens"):
        assert f">{port}</td>" in diagram
    assert '<td class="system" rowspan="3">Tokenizer</td>' in diagram
    # Every system block of the package was drawn: as many diagrams as blocks in the sources.
    blocks = sum(Path(m.__file__).read_text().count(".. pydrake_system::")
                 for m in map(importlib.import_module, modules))
    drawn = sum(p.read_text().count('<table class="pydrake-system">') for p in tmp_path.rglob("*.html"))
    assert blocks >= 10 and drawn >= blocks


CITATION = re.compile(r"docs/(\w+)\.md §(\d+)")


def _repository_texts():
    for pattern in ("ttp_drake/**/*.py", "tests/*.py", "benchmarks/*", "notebooks/*.ipynb",
                    "models/**/*.yaml", "models/**/*.md", "diagrams/*.yaml", "docs/*", "*.md", "Makefile",
                    "setup.py"):
        for p in ROOT.glob(pattern):
            if p.is_file() and p.suffix not in (".png", ".svg", ".safetensors", ".json"):
                yield p


def test_what_the_code_cites_the_repository_holds():
    sections = {p.stem: set(re.findall(r"^## §(\d+)", p.read_text(), re.M))
                for p in (ROOT / "docs").glob("*.md")}
    assert {"design", "paper", "platform"} <= set(sections)
    stale = re.compile(r"facts section|architecture section|architecture's diagram|shared/(design|reference)"
                       r"|facts\.md|architecture\.md|style-examples")
    cited = 0
    for path in _repository_texts():
        if path.name == "test_docs.py":
            continue
        text = path.read_text(errors="replace")
        where = path.relative_to(ROOT)
        found = stale.search(text)
        assert not found, f"{where}: cites a document outside the repository: {found[0]}"
        for doc, section in CITATION.findall(text):
            assert section in sections.get(doc, ()), f"{where}: docs/{doc}.md §{section} does not exist"
            cited += 1
    assert cited >= 20

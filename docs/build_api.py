"""Builds the API reference of `ttp_drake` from its docstrings with pdoc: `make docs`.

    python docs/build_api.py OUT_DIR

Docstrings are Markdown. A `.. pydrake_system::` block, in which a LeafSystem lists its ports
the way pydrake's own systems do, is drawn as the port diagram of Drake's documentation: the
input ports with arrows into a box holding the system's name, the output ports with arrows out
of it. A block that is not such a list (bad YAML, a key other than name / input_ports /
output_ports) stops the build, and so does any warning pdoc gives (a module that does not
import, an annotation it cannot read): the exit status is 1 and each is printed.
"""

from __future__ import annotations

import html
import re
import sys
import textwrap
import warnings
from pathlib import Path

import pdoc
import pdoc.render
import pdoc.render_helpers
import yaml

HERE = Path(__file__).resolve().parent
PACKAGE = "ttp_drake"
# The directive line, then every line indented deeper than it or blank.
_BLOCK = re.compile(r"^(?P<indent>[ \t]*)\.\. pydrake_system::[ \t]*\n"
                    r"(?P<body>(?:(?P=indent)[ \t]+\S.*\n|[ \t]*\n)*)", re.MULTILINE)
_KEYS = {"name", "input_ports", "output_ports"}


class DocError(ValueError):
    pass


def parse_system_block(body: str, where: str) -> tuple[str, list[str], list[str]]:
    """The block's YAML -> (name, input ports, output ports)."""
    try:
        spec = yaml.safe_load(textwrap.dedent(body))
    except yaml.YAMLError as e:
        raise DocError(f"{where}: pydrake_system block is not YAML: {e}") from None
    if not isinstance(spec, dict) or not isinstance(spec.get("name"), str):
        raise DocError(f"{where}: pydrake_system block needs `name: SystemName`")
    if set(spec) - _KEYS:
        raise DocError(f"{where}: pydrake_system block has unknown keys {sorted(set(spec) - _KEYS)}")
    ports = []
    for key in ("input_ports", "output_ports"):
        value = spec.get(key) or []
        if not isinstance(value, list) or not all(isinstance(p, str) and p for p in value):
            raise DocError(f"{where}: pydrake_system {key} must be a list of port names, got {value!r}")
        ports.append(value)
    return spec["name"], ports[0], ports[1]


def system_html(name: str, inputs: list[str], outputs: list[str]) -> str:
    """One table row per port, the system's box spanning them all (as Drake's docs draw it)."""
    rows = max(len(inputs), len(outputs), 1)
    out = ['<table class="pydrake-system">']
    for i in range(rows):
        cells = []
        cells.append(f'<td class="port in">{html.escape(inputs[i])}</td><td class="arrow">&rarr;</td>'
                     if i < len(inputs) else '<td></td><td></td>')
        if i == 0:
            cells.append(f'<td class="system" rowspan="{rows}">{html.escape(name)}</td>')
        cells.append(f'<td class="arrow">&rarr;</td><td class="port out">{html.escape(outputs[i])}</td>'
                     if i < len(outputs) else '<td></td><td></td>')
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def render_system_blocks(docstring: str, where: str = "docstring") -> str:
    """Markdown with every pydrake_system block replaced by its HTML port diagram."""

    def one(m: re.Match) -> str:
        return "\n" + system_html(*parse_system_block(m.group("body"), where)) + "\n\n"

    return _BLOCK.sub(one, docstring if docstring.endswith("\n") else docstring + "\n")


def _to_markdown(docstring: str, module: pdoc.doc.Module, default_docformat: str) -> str:
    return _original_to_markdown(render_system_blocks(docstring, module.name), module, default_docformat)


_original_to_markdown = pdoc.render_helpers.to_markdown


def build(out_dir: Path) -> list[str]:
    """Writes the reference into out_dir; returns the warnings (empty when clean)."""
    from ttp_drake import __version__

    # The template's filter calls render_helpers.to_markdown by name: put ours in its place.
    pdoc.render_helpers.to_markdown = _to_markdown
    pdoc.render.configure(docformat="markdown", template_directory=HERE / "api_template",
                          footer_text=f"ttp-drake {__version__}", show_source=True, search=True)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        pdoc.pdoc(PACKAGE, output_directory=out_dir)
    # Only what pdoc itself reports: the libraries' own import-time deprecations are not ours.
    return [f"{w.category.__name__}: {w.message}" for w in caught
            if Path(w.filename).resolve().is_relative_to(Path(pdoc.__file__).resolve().parent)]


def main(argv: list[str]) -> int:
    out = Path(argv[1] if len(argv) > 1 else "out/docs/api")
    try:
        problems = build(out)
    except DocError as e:
        print(f"build_api: {e}", file=sys.stderr)
        return 1
    for p in problems:
        print(f"build_api: {p}", file=sys.stderr)
    print(f"API reference: {out / (PACKAGE + '.html')}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

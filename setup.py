"""Maps the top-level `models/` and `diagrams/` folders into the package at build time.

The repository keeps them beside `ttp_drake/` (docs/design.md); in the wheel they become
`ttp_drake/models` and `ttp_drake/diagrams`, where `ttp_drake.resources` finds them with
`importlib.resources`. Everything else is in pyproject.toml.
"""

from pathlib import Path

from setuptools import find_packages, setup

DATA = {"ttp_drake.models": "models", "ttp_drake.diagrams": "diagrams"}


def data_packages() -> list[str]:
    """Every folder under the data folders, as a package name (setuptools copies data per package)."""
    names = []
    for package, folder in DATA.items():
        names.append(package)
        for d in sorted(p for p in Path(folder).rglob("*") if p.is_dir() and p.name != "__pycache__"):
            names.append(".".join((package, *d.relative_to(folder).parts)))
    return names


packages = data_packages()
setup(
    packages=find_packages(include=["ttp_drake", "ttp_drake.*"]) + packages,
    package_dir=DATA,
    package_data={name: ["*"] for name in packages},
)

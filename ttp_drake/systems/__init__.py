"""LeafSystems: thin wrappers over the plain functions in `perception/`, `manipulation/`, ...

Each system holds ports, state and scheduling only; the math is in a function next door that
the unit tests call without a diagram.
"""

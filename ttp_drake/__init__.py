"""ttp-drake: the Transformer Task Planner (CoRL 2022) as a Drake systems diagram."""

__version__ = "0.1.0"

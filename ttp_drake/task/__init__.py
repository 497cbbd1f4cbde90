"""The abstract dishwasher-loading domain: no Drake, no torch.

Categories, kitchen layout and rack geometry, dishwasher rules, preferences, the expert,
session records, the generator, metrics and the instance-token function all live here, so
that the learned planner, the Drake scene and perception read one definition.
"""

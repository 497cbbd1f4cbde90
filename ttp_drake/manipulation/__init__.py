"""Grasp candidates and the arm's primitives (plain functions; the LeafSystem that plays them
is `ttp_drake.systems.plan_player`)."""

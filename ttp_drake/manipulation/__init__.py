"""Grasp candidates and the arm's primitives (plain functions; the LeafSystem that plays them
is `ttp_drake.systems.pick_place_controller`)."""

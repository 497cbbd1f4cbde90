"""Drake model building: dishes, Panda arm + hand, dishwasher, kitchen (SDFormat, all primitives).

Every model is generated from the task domain's numbers (`ttp_drake.task.categories` and
`ttp_drake.task.layout`) by the functions here and shipped under `models/` so users can read
them; `python -m ttp_drake.scene.models` rewrites the shipped files, and a test checks that
the shipped files equal what the generators produce.
"""

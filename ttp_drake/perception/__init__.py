"""Perception: three RGB-D cameras to the planner's instance tokens (numpy and open3d only).

- `fusion`: depth + colour images to one coloured world cloud, downsampled, cropped to the
  work areas (counter, top rack, bottom rack, sink).
- `segmentation`: support planes out (RANSAC), the rest clustered (DBSCAN), clusters split
  by colour and by size, rejected with a reason when too small or too large.
- `classify`: category from the median colour against the task domain's palette, checked
  against the cluster's size; an unknown colour stays unknown.
- `objects`: per-object position and orientation, the whole cloud -> detections pipeline.
- `real2sim`: the paper's per-work-area maps (docs/paper.md §4) from hardware to simulation coordinates.
- `observation`: detections + dishwasher state -> `task.tokens.Observation` -> tokens.
- `demo`: a prompt from a demonstration (a session file or a sequence of snapshots).

Nothing here reads simulator ground truth: the inputs are images, camera poses and
intrinsics, and the kitchen's layout.
"""

# An attempt, not shipped (README, "What was tried"): models/recipes/ttp.yaml with
# max_updates 2000 instead of 1000; trained from scratch on preferences_600.yaml's data.
model:
  kind: ttp
  category_dim: 16
  pose_dim: 24
  temporal_dim: 16
  marker_dim: 8
  ff_dim: 128
  timestep_encoding: fourier
  use_slots: true
  num_slots: 50
  slot_iters: 3
  memory: slots+tokens
  category_bias: true
train:
  optimizer: adamw
  lr: 0.002
  weight_decay: 0.01
  grad_clip: 1.0
  lr_decay: 0.9995
  lr_decay_every: 10
  batch_pairs: 32
  decisions_per_pair: 4
  max_updates: 2000
  max_minutes: 0
  val_every: 250
  val_pairs: 200
  patience: 100
  val_split: preferences
  val_fraction: 0.05
  prompt_shift_m: 1.5
  prompt_shift_fraction: 0.5
  seed: 0
  threads: 1

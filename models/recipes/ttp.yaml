# The shipped TTP checkpoint's model and training config (`ttp-drake train --config`).
# Smaller than the paper's 256-wide model so that it trains on 2 CPU cores in under 30 min:
# instance embedding 64 = category 16 + pose 24 + timestep 16 + marker 8, 2 layers, 2 heads,
# feed-forward 128, slot attention 50 slots x 3 iterations as in the paper. The decoder
# cross-attends to the slots and to the encoded prompt tokens, with a learned bonus on the
# attention logits for prompt tokens of the same bounding box (category_bias): without it,
# every variant tried (slots or not, learned or Fourier timestep, 64 or 128 wide) plateaued
# at ~0.80-0.84 validation category accuracy, using the prompt only for rack membership,
# not for the order. The paper's SGD recipe (the default of `ttp-drake train`) learned too
# slowly on CPU; this uses AdamW. A fixed 2000 updates (not a time limit), so the run is the
# same however busy the machine. Prompts of many styles (the data's dynamic and person
# sessions) and, for half of them, the counter dishes moved by up to 1.5 m (prompt_shift_m):
# the same demonstration recorded in another kitchen's frame, as the authors' sessions are.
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

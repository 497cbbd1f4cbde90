# GNN-RL baseline (docs/paper.md §2; the paper's appendix C.1): the GNN-IL network (attention
# GNN over the situation's instances, 12 attributes + a one-hot of the training preference, hidden 128),
# trained by REINFORCE in the task domain (ttp_drake/learning/reinforce.py) on the TTP's
# training preferences, with no sessions and no expert. Reward: the paper's +1 per pick of the
# category the preference order says comes next, placed on its preferred rack; plus one term of
# shaping the paper does not have (done_bonus: on closing the dishwasher at the end, + 1 x the
# fraction of the dishes rewarded), without which no episode ever ends.
# Choices, from 5-minute trials on the 200 preferences (one thread, shared machine):
# - lr 0.001 (GNN-IL's); 0.0003 learnt half as fast (reward per dish 0.21 vs 0.29 at 5 min).
# - gamma 0.9: with 0.97 most steps were idle rack toggles (730 of 1030 decisions).
# - entropy_coef 0.05: with 0.01 the choices collapsed (entropy 0.04 nats) within 125 updates.
# - groups of 4 episodes on one scene: the baseline of a step is the others' return at that step.
# - full visibility only (dynamic_fraction 0): the 10 minutes go to the settings it is asked for.
# - Adam without weight decay; the paper's 200 epochs do not apply (no dataset): 10 minutes.
model:
  kind: gnn
  gnn_hidden: 128
  gnn_layers: 2
reinforce:
  optimizer: adam
  lr: 0.001
  weight_decay: 0.0
  grad_clip: 1.0
  episodes_per_update: 32
  group_size: 4
  gamma: 0.9
  entropy_coef: 0.05
  done_bonus: 1.0
  min_dishes: 6
  max_dishes: 14
  dynamic_fraction: 0.0
  max_updates: 100000
  max_minutes: 10
  val_every: 25
  val_episodes: 64
  seed: 0
  threads: 1

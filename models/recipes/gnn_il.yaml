# GNN-IL baseline (docs/paper.md §2): attention GNN over the instances, input 12 attributes +
# a one-hot of the training preference (its size grows to the number of training
# preferences; an unseen preference is all zeros), hidden 128, Adam lr 0.01, weight decay
# 1e-3, batches of 32 decisions. Trained on the same sessions as the shipped TTP. One change:
# lr 0.001, not the paper's 0.01, which diverged here (loss spikes to 170, 0.44 validation
# accuracy on the seen preferences after 750 updates).
model:
  kind: gnn
  gnn_hidden: 128
  gnn_layers: 2
train:
  optimizer: adam
  lr: 0.001
  weight_decay: 0.001
  grad_clip: 1.0
  batch_pairs: 8
  decisions_per_pair: 4
  max_updates: 100000
  max_minutes: 5
  val_every: 250
  val_pairs: 200
  val_split: sessions
  val_fraction: 0.05
  threads: 1

"""The learned planner (torch): tensors from instance tokens, encoders, the TTP model, the
GNN baseline, the paired-session dataset, training, and closed-loop rollout evaluation.

`ttp_drake.task.policy` is torch-free: it holds the policy interface every planner
(learned, expert, random) implements, so the task domain and the station can use it.
"""

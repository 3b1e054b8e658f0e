# The privileged-state upper bound (docs/validity.md): BC on proprioception + object state from 25
# demonstrations (recorded with DART-style action noise 0.1), 2 seeds, 50 evaluation episodes per
# run. A task counts as done only when this reaches at least 90 % at lr 1e-3 and at lr 1e-4
# alike (`--set lr=0.0001`).
tasks: all
encoders: [state]
demos: [25]
seeds: 2
view: full
image_size: 48
head: protocol
train_steps: 20000
demo_noise: 0.1
lr: 0.001
batch: 128
eval_episodes: 50
eval_envs: 10
threads: 2

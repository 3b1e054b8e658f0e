# Every registered task in a short time on 2 cores: ResNet-18 (random) at 48 px (rendered and network input), 2 seeds,
# 5 and 25 demos, 2000 gradient steps at lr 1e-3, 10 evaluation episodes run 10 side by side.
tasks: all
encoders: [resnet18:random, state]
demos: [5, 25]
seeds: 2
view: full
image_size: 48
encoder_input_size: 48
head: protocol
train_steps: 2000
lr: 0.001
batch: 128
eval_episodes: 10
eval_envs: 10
threads: 1
encoder_threads: 2

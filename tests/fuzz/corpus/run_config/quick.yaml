# Every registered task in a short time on 2 cores (docs/validity.md, "The quick profile's
# resolution"): ResNet-18 (random) and the privileged-state policy at 96 px (rendered and network
# input: the smallest objects of interest span 8 px or more), 2 seeds, 10 and 25 demonstrations
# recorded with DART-style noise 0.1, 2000 gradient steps at lr 1e-3 (8000 on the kitchen, whose
# state policy at 2000 steps and 25 demos reached 54 % and 0 %), 50 evaluation episodes run 10 side
# by side.
tasks: all
encoders: [resnet18:random, state]
demos: [10, 25]
seeds: 2
view: full
image_size: 96
encoder_input_size: 96
head: protocol
train_steps: {metaworld: 2000, robosuite: 2000, kitchen: 8000}
lr: 0.001
batch: 128
demo_noise: 0.1
eval_episodes: 50
eval_envs: 10
threads: 2
encoder_threads: 2

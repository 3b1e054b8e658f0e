# The protocol's numbers (docs/run.md, the run config's defaults): BC head over frozen features, 55k/110k steps,
# Adam 1e-4, batch 128, 100 evaluation episodes, 4 seeds, 5/10/25 demos (50 for RoboSuite).
tasks: all
encoders: [resnet50:random]
demos: [5, 10, 25, 50]
seeds: 4
view: full
mark: false
temp: false
image_size: 224
precision: fp32
head: protocol
train_steps: {metaworld: 55000, robosuite: 55000, kitchen: 110000}
max_demos: {metaworld: 25, robosuite: 50, kitchen: 25}
lr: 0.0001
batch: 128
eval_episodes: 100
eval_envs: 10
demo_seed: 0
eval_seed: 1000000
threads: 2
encoder_threads: 2

# The CI regression sweep: the privileged-state policy and ResNet-18 (random) at 48 px on every
# registered task, 5 demos (recorded with DART-style noise 0.1), 2 seeds, 10 evaluation episodes.
# The committed baseline is bench/configs/ci_baseline.json (bench regress; regenerated as
# docs/run.md says); runs of tasks added since are named by regress and not yet checked.
tasks: all
encoders: [state, resnet18:random]
demos: [5]
seeds: 2
view: full
image_size: 48
encoder_input_size: 48
train_steps: 1000
lr: 0.001
demo_noise: 0.1
batch: 128
eval_episodes: 10
eval_envs: 10
threads: 2
encoder_threads: 2

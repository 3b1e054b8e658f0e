# R3M's evaluation protocol as an alternative: BatchNorm input, MLP 256-256, proprioception
# appended, Adam 1e-3, batch 32, 20,000 steps, evaluated every 2,000 steps; the best evaluation is
# the run's success rate (each record lists all of them).
tasks: all
encoders: [resnet50:random]
demos: [5, 10, 25, 50]
seeds: 4
head: r3m
proprio: true
lr: 0.001
batch: 32
train_steps: 20000
ablation: r3m
eval_every: 2000

# +Temp ablation at the protocol's numbers: the last 3 frame embeddings concatenated.
tasks: all
encoders: [resnet50:random]
demos: [5, 10, 25, 50]
seeds: 4
temp: true
ablation: temp

# +Temp ablation (temporal frame stacking) at the protocol's numbers: the last 3 frame embeddings
# concatenated. Its records keep the ablation label `temp` (and the record field `temp`).
tasks: all
encoders: [resnet50:random]
demos: [5, 10, 25, 50]
seeds: 4
temporal: true
ablation: temp

# +Act ablation at the protocol's numbers: an encoder pretrained with an action-classification
# loss. No such checkpoint ships with the project, so `encoders` is empty: pass it with
# --encoder motion=PATH (bench run fails with a clear error otherwise).
tasks: all
encoders: []
demos: [5, 10, 25, 50]
seeds: 4
ablation: act

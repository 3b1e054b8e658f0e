# +Mark ablation at the protocol's numbers: the red marker on the end effector in the
# demonstrations and the evaluation environment (pass an encoder pretrained with marked frames).
tasks: all
encoders: [resnet50:random]
demos: [5, 10, 25, 50]
seeds: 4
mark: true
ablation: mark

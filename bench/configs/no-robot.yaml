# Figure 6 at the protocol's numbers: view no-robot in both demonstrations and evaluation.
tasks: all
encoders: [resnet50:random]
demos: [5, 10, 25, 50]
seeds: 4
view: no-robot

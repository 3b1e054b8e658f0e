# Pretraining of ResNet backbones on clip datasets: the motion encoder and the baselines'
# objectives (one file each under objectives/), resumable state, loss curves, export as project
# encoder checkpoints (docs/pretrain.md).
add_library(encoder_pretrain STATIC
  pretrain.cpp
  settings.cpp
  clip_set.cpp
  augment.cpp
  networks.cpp
  objective.cpp
  objectives/motion.cpp
  objectives/action.cpp
  objectives/mocov2.cpp
  objectives/vicreg.cpp
  objectives/vip.cpp
  objectives/r3m.cpp
  trainer.cpp
  export_backbone.cpp
  evaluation.cpp
  loss_curve.cpp
)
target_link_libraries(encoder_pretrain PUBLIC encoder encoder_datasets)

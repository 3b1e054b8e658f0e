# Pretraining of ResNet backbones on clip datasets: the motion encoder and the baselines'
# objectives, resumable state, loss curves, export as project encoder checkpoints (docs/pretrain.md).
add_library(encoder_pretrain STATIC pretrain.cpp loss_curve.cpp)
target_link_libraries(encoder_pretrain PUBLIC encoder encoder_datasets)

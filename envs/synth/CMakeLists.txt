# Synthetic egocentric clips: a floating articulated hand manipulating objects, rendered without it.
add_library(envs_synth hand_model.cpp synth_clip.cpp)
target_link_libraries(envs_synth PUBLIC envs_renderer encoder_datasets)
target_include_directories(envs_synth PRIVATE ${OpenCV_INCLUDE_DIRS})

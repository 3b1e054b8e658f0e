# The policy library: behavioral-cloning heads over frozen features or privileged state (libtorch),
# and the torch-free observation composer shared by training and evaluation.
# encoder/ found Torch and made its imported targets global; link those same targets.
if(NOT TARGET torch)
  find_package(Torch REQUIRED)
endif()
add_library(policy STATIC
  bc_policy.cpp
  observation.cpp
)
target_link_libraries(policy PUBLIC torch cpu_threads Threads::Threads)

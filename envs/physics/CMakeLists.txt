add_library(envs_physics asset_path.cpp body_model.cpp mesh_loader.cpp urdf_loader.cpp sim_state.cpp world.cpp)
target_link_libraries(envs_physics PUBLIC Eigen3::Eigen bullet64 PRIVATE urdfdom::urdfdom_model console_bridge assimp::assimp)
target_compile_definitions(envs_physics PRIVATE MB_ASSET_DIR="${MB_ASSET_DIR}")

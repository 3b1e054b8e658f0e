# Egocentric clip datasets (no libtorch): the on-disk clip format and importers.
add_library(encoder_datasets STATIC clip_dataset.cpp epic_import.cpp)
target_link_libraries(encoder_datasets PUBLIC ${HDF5_CXX_LIBRARIES} nlohmann_json::nlohmann_json
                      PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(encoder_datasets PUBLIC ${HDF5_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

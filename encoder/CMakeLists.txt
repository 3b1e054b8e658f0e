# The encoder library: the Encoder interface and registry, ResNet backbones (libtorch), checkpoint
# import, the oneDNN inference engine, image/HDF5 input, .npy output and the feature cache.
find_package(Torch REQUIRED)
find_package(ZLIB REQUIRED)
# find_package's imported targets are local to this folder; bench and the tests link `encoder`
# and so need to see them too.
get_directory_property(_mb_imported IMPORTED_TARGETS)
foreach(t IN LISTS _mb_imported)
  get_target_property(_mb_global ${t} IMPORTED_GLOBAL)
  if(NOT _mb_global)
    set_target_properties(${t} PROPERTIES IMPORTED_GLOBAL TRUE)
  endif()
endforeach()

# The oneDNN engine links the system oneDNN (Debian's libdnnl-dev). It is on by default only when
# libtorch is the system one (which links the same libdnnl); an official libtorch bundles its own
# oneDNN, and mixing the two in one process is not safe, so there the libtorch backend is used.
find_path(DNNL_INCLUDE_DIR oneapi/dnnl/dnnl.hpp)
find_library(DNNL_LIBRARY NAMES dnnl)
set(_mb_onednn_default OFF)
if(DNNL_INCLUDE_DIR AND DNNL_LIBRARY AND TORCH_INSTALL_PREFIX MATCHES "^/usr/?$")
  set(_mb_onednn_default ON)
endif()
option(MB_ENCODER_ONEDNN "Build the oneDNN CPU inference engine of the encoders" ${_mb_onednn_default})
if(MB_ENCODER_ONEDNN AND NOT (DNNL_INCLUDE_DIR AND DNNL_LIBRARY))
  message(FATAL_ERROR "MB_ENCODER_ONEDNN is ON but oneDNN (libdnnl-dev) was not found")
endif()
message(STATUS "encoder: oneDNN engine ${MB_ENCODER_ONEDNN}")

# The thread count of libtorch and OpenBLAS, shared with policy/ (which does not link the encoder).
add_library(cpu_threads STATIC cpu_threads.cpp)
target_link_libraries(cpu_threads PUBLIC ${TORCH_LIBRARIES} PRIVATE ${CMAKE_DL_LIBS})

add_library(encoder STATIC
  checkpoint.cpp
  feature_cache.cpp
  features.cpp
  hash.cpp
  image_io.cpp
  npy.cpp
  torchscript_encoder.cpp
  onednn_resnet.cpp
  perf.cpp
  resnet.cpp
  resnet_encoder.cpp
)
target_link_libraries(encoder PUBLIC ${TORCH_LIBRARIES} cpu_threads PRIVATE ${HDF5_CXX_LIBRARIES} opencv_core opencv_imgproc
                      opencv_imgcodecs ZLIB::ZLIB ${CMAKE_DL_LIBS})
target_include_directories(encoder PRIVATE ${HDF5_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
if(MB_ENCODER_ONEDNN)
  target_compile_definitions(encoder PRIVATE MB_HAVE_ONEDNN=1)
  target_include_directories(encoder PRIVATE ${DNNL_INCLUDE_DIR})
  find_package(OpenMP REQUIRED)
  target_link_libraries(encoder PRIVATE ${DNNL_LIBRARY} OpenMP::OpenMP_CXX)
else()
  target_compile_definitions(encoder PRIVATE MB_HAVE_ONEDNN=0)
endif()

# Egocentric clip datasets for pretraining (no libtorch).
add_subdirectory(datasets)
target_link_libraries(encoder PUBLIC encoder_datasets)
add_subdirectory(pretrain)

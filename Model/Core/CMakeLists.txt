# VTK-free colour-model maths (k-means, per-cluster linear colour model, attenuation
# propagation under a new opacity map), shared by the Model VTK module and its unit tests.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
add_library(ProxyImagesColorModelCore STATIC
  AttenuationPropagation.cxx
  ColorModel.cxx
  KMeans.cxx
  NearestCentroid.cxx)
target_include_directories(ProxyImagesColorModelCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ProxyImagesColorModelCore PUBLIC Eigen3::Eigen Threads::Threads)
set_target_properties(ProxyImagesColorModelCore PROPERTIES POSITION_INDEPENDENT_CODE ON)

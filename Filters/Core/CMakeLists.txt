# Plain C++ maths shared by the VTK filters and their unit tests. No VTK here.
add_library(ProxyImagesCore STATIC
  ProxyCamera.cxx
  IntervalBinning.cxx
  ProxyCompositing.cxx
  PieceComposition.cxx
  TransferTables.cxx
  RayIntegrator.cxx
  MacroCellGrid.cxx
  ProxyScalar.cxx
  GridGeometry.cxx
  VolumeSampler.cxx
  ProxyTracer.cxx
  CameraSets.cxx
  DepthSegments.cxx)
target_include_directories(ProxyImagesCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
if (TARGET glm::glm)
  target_link_libraries(ProxyImagesCore PUBLIC glm::glm)
endif ()
set_target_properties(ProxyImagesCore PROPERTIES POSITION_INDEPENDENT_CODE ON)

paraview_add_plugin(ProxyImages
  VERSION "${PROJECT_VERSION}"
  MODULES ProxyImages::Contract ProxyImages::Filters ProxyImages::IO ProxyImages::Representations
    ProxyImages::Model
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Contract/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../IO/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Representations/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Model/vtk.module"
  SERVER_MANAGER_XML ProxyImagesFilters.xml ProxyImagesSources.xml ProxyImagesIO.xml
    ProxyImagesRepresentations.xml ProxyImagesModel.xml)

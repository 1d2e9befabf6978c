paraview_add_plugin(ProxyImages
  VERSION "${PROJECT_VERSION}"
  MODULES ProxyImages::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML ProxyImagesFilters.xml ProxyImagesSources.xml)

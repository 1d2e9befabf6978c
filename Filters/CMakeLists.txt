set(classes
  vtkProxyAnalyticVolume
  vtkProxyImageGenerator)

vtk_module_add_module(ProxyImages::Filters
  CLASSES ${classes}
  SOURCES ProxyDistributed.cxx ProxyScalarArray.cxx
  PRIVATE_HEADERS ProxyDistributed.h ProxyScalarArray.h)
vtk_module_link(ProxyImages::Filters PRIVATE ProxyImagesCore)

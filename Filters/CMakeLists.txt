set(classes
  vtkProxyAnalyticVolume
  vtkProxyImageGenerator)

vtk_module_add_module(ProxyImages::Filters
  CLASSES ${classes})
vtk_module_link(ProxyImages::Filters PRIVATE ProxyImagesCore)

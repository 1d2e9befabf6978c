set(classes
  vtkProxyImageCompositingDepth
  vtkProxyImageMapper
  vtkProxyImageRepresentation)

vtk_module_add_module(ProxyImages::Representations
  CLASSES ${classes})
# The pass library (Rendering/Core) and the proxy-set import do the drawing.
vtk_module_link(ProxyImages::Representations PRIVATE ProxyImagesCore ProxyImagesRendering
  ProxyImagesProxySetImport)
# The colour model (GLSL prediction pass: propagation ratios, and the C++ reference of the
# CheckRenderTargets comparison). The field data is read by ProxyImages::Contract (vtk.module).
vtk_module_link(ProxyImages::Representations PRIVATE ProxyImagesColorModelCore)

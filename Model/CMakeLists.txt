# ProxyImages::Model: the colour-model trainer (Color Model) and CPU prediction (Predict
# Colors). The maths is in Model/Core (ProxyImagesColorModelCore, no VTK), linked privately.
set(classes
  vtkProxyColorModel
  vtkProxyPredictColors)

vtk_module_add_module(ProxyImages::Model
  CLASSES ${classes}
  SOURCES ProxyModelFieldData.cxx
  PRIVATE_HEADERS ProxyModelFieldData.h)
vtk_module_link(ProxyImages::Model PRIVATE ProxyImagesColorModelCore)

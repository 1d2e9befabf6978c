# ProxyImages::Model: the colour-model trainer (Color Model) and CPU prediction (Predict
# Colors). The maths is in Model/Core (ProxyImagesColorModelCore, no VTK), linked privately; the
# field data is read and written by the contract module (ProxyImages::Contract,
# Contract/ProxyFieldData.h).
set(classes
  vtkProxyColorModel
  vtkProxyPredictColors)

vtk_module_add_module(ProxyImages::Model
  CLASSES ${classes})
vtk_module_link(ProxyImages::Model PRIVATE ProxyImagesColorModelCore ProxyImagesCore)

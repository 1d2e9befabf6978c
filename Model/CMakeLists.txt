# ProxyImages::Model: the colour-model trainer (Color Model) and CPU prediction (Predict
# Colors). The maths is in Model/Core (ProxyImagesColorModelCore, no VTK), linked privately; the
# field data is read and written by the contract module (ProxyImages::Contract,
# Contract/ProxyFieldData.h).
set(classes
  vtkProxyColorModel
  vtkProxyPredictColors)

# The old name of the proxies' field-data reader (a static library here until it moved to
# ProxyImages::Contract): kept, with the forwarding header ProxyModelFieldData.h, for its users
# not converted yet (the representation, TestGenerator*).
add_library(ProxyImagesModelFieldData INTERFACE)
target_include_directories(ProxyImagesModelFieldData INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ProxyImagesModelFieldData INTERFACE ProxyImages::Contract
  ProxyImagesColorModelCore ProxyImagesCore VTK::CommonDataModel)

vtk_module_add_module(ProxyImages::Model
  CLASSES ${classes})
vtk_module_link(ProxyImages::Model PRIVATE ProxyImagesColorModelCore ProxyImagesCore)

# ProxyImages::Contract: the proxy data set's contract.
# - ProxyContract.h + ProxyCameraModels.glsl: VTK-free names and the camera-model enum (the
#   interface target ProxyImagesContractHeaders, defined in the top-level CMakeLists.txt so
#   that the VTK-free cores can use it before the modules are built).
# - ProxyFieldData: the one reader and writer of proxy field data (VTK in, plain structs out).
# - vtkProxyThreading: the vtkSMPTools backend of ProxyImages' threaded loops.
set(classes
  vtkProxyThreading)

vtk_module_add_module(ProxyImages::Contract
  CLASSES ${classes}
  SOURCES ProxyFieldData.cxx
  PRIVATE_HEADERS ProxyFieldData.h ProxyContract.h ProxyCameraModels.glsl)
# CameraSpec (Filters/Core) and ColorModel (Model/Core): plain C++ structs of the readers'
# outputs; their users link these cores themselves.
vtk_module_link(ProxyImages::Contract PUBLIC ProxyImagesContractHeaders
  PRIVATE ProxyImagesCore ProxyImagesColorModelCore)
vtk_module_include(ProxyImages::Contract PUBLIC
  "$<TARGET_PROPERTY:ProxyImagesCore,INTERFACE_INCLUDE_DIRECTORIES>")

# ProxyImages::IO: the proxy image bundle (*.pxi.exr), a multi-part OpenEXR file.
# OpenEXR is linked privately: no OpenEXR type appears in the public headers.
find_package(OpenEXR 3.1 REQUIRED CONFIG)

set(classes
  vtkProxyImageBundleReader
  vtkProxyImageBundleWriter)

vtk_module_add_module(ProxyImages::IO
  CLASSES ${classes}
  SOURCES ProxyBundleFormat.cxx ExrHeaderScan.cxx
  PRIVATE_HEADERS ProxyBundleFormat.h ExrHeaderScan.h)
vtk_module_link(ProxyImages::IO PRIVATE OpenEXR::OpenEXR)

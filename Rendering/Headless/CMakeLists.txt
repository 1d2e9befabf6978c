# proxyimages-render: the headless command-line renderer (Documentation/user-guide-headless.md).
# Its own EGL context (libepoxy, no X server), the pass library (ProxyImagesRendering), the
# ProxySet import (ProxyImagesProxySetImport), the bundle reader (ProxyImages::IO), vtkCamera /
# vtkRenderer / vtkLightKit for ParaView's camera and lights (no render window), OpenImageIO to
# write PNG / EXR.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PROXYIMAGES_EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(PROXYIMAGES_EGL REQUIRED IMPORTED_TARGET egl)
# OpenImageIO through pkg-config: Debian's CMake config names /usr/include/opencv4 (missing).
pkg_check_modules(PROXYIMAGES_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# The EGL context (also used by the pass library's own GL tests, Testing/Headless).
add_library(ProxyImagesEglContext STATIC EglContext.cxx)
target_include_directories(ProxyImagesEglContext PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ProxyImagesEglContext PUBLIC PkgConfig::PROXYIMAGES_EPOXY PkgConfig::PROXYIMAGES_EGL)

add_executable(proxyimages-render
  proxyimages-render.cxx
  HeadlessOptions.cxx
  HeadlessView.cxx
  OpacityMap.cxx
  JsonParser.cxx
  ConsoleMessages.cxx
  OutputTarget.cxx
  RenderSession.cxx)
target_include_directories(proxyimages-render PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(proxyimages-render PRIVATE
  PROXYIMAGES_VERSION="${PROJECT_VERSION}"
  PROXYIMAGES_PARAVIEW_VERSION="${ParaView_VERSION}")
target_link_libraries(proxyimages-render PRIVATE
  ProxyImagesEglContext
  ProxyImagesRendering
  ProxyImagesProxySetImport
  ProxyImages::IO
  ProxyImagesCore
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::RenderingCore
  PkgConfig::PROXYIMAGES_EPOXY
  PkgConfig::PROXYIMAGES_EGL
  PkgConfig::PROXYIMAGES_OIIO)

cmake_minimum_required(VERSION 3.13)
project(ProxyImages VERSION 0.1.0 LANGUAGES C CXX)

# The plugin must land in <build>/lib/ProxyImages/ProxyImages.so whatever the prefix.
set(CMAKE_INSTALL_LIBDIR "lib" CACHE STRING "Library directory")
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(BUILD_TESTING "Build the tests" ON)

# VTK comes only through ParaView (never find_package(VTK): Debian's separate VTK 9.1 would mix in).
find_package(ParaView REQUIRED)
find_package(glm QUIET)

# The proxy data contract's VTK-free part (Contract/ProxyContract.h: array and field-data names,
# the camera-model enum, ProxyCameraModels.glsl), used by the cores and the VTK modules. The
# VTK part of the contract is the module ProxyImages::Contract (Contract/vtk.module).
add_library(ProxyImagesContractHeaders INTERFACE)
target_include_directories(ProxyImagesContractHeaders INTERFACE
  "${CMAKE_CURRENT_SOURCE_DIR}/Contract")

# VTK-free maths (camera models, interval binning, compositing, ray integration).
add_subdirectory(Filters/Core)
target_link_libraries(ProxyImagesCore PUBLIC ProxyImagesContractHeaders)
# VTK-free colour-model maths (k-means, per-cluster linear model, attenuation propagation).
add_subdirectory(Model/Core)
# The GLSL pass library (VTK-free, OpenGL 3.3 core via libepoxy) and its proxy-set import.
add_subdirectory(Rendering)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  PLUGINS ${plugins})

# The headless command-line renderer (EGL, no X server; Rendering/Headless).
add_subdirectory(Rendering/Headless)

if (BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()

# libFuzzer target of the bundle reader (clang only; scripts/fuzz-reader.sh), never in ctest.
option(PROXYIMAGES_FUZZ "Build the bundle reader's libFuzzer target" OFF)
if (PROXYIMAGES_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()

# Every Test*.cxx here is one ctest test. Tests named TestCore* link only the VTK-free maths;
# the others also link the ProxyImages::Filters VTK module.
file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
# OpenImageIO for image metrics (ImageMetrics.h). Through pkg-config: Debian's CMake config of
# OpenImageIO names /usr/include/opencv4, which is not installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
foreach (src IN LISTS test_sources)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ProxyImagesCore)
  if (NOT name MATCHES "^TestCore")
    target_link_libraries(${name} PRIVATE ProxyImages::Filters VTK::CommonCore VTK::CommonDataModel
      VTK::CommonExecutionModel VTK::RenderingCore)
  endif ()
  # TestBundle*: the EXR bundle reader/writer, with OpenEXR to craft damaged files.
  if (name MATCHES "^TestBundle" AND TARGET ProxyImages::IO)
    find_package(OpenEXR 3.1 REQUIRED CONFIG)
    target_link_libraries(${name} PRIVATE ProxyImages::IO VTK::IOCore OpenEXR::OpenEXR)
  endif ()
  # TestGenerator*: the contract's field-data reader (the camera they were made with).
  if (name MATCHES "^TestGenerator" AND TARGET ProxyImages::Contract)
    target_link_libraries(${name} PRIVATE ProxyImages::Contract)
  endif ()
  # TestCoreRendering*: the pass library's GL-free parts (CPU geometry, pass graph); no GL
  # context, so they must not call anything that issues GL calls.
  if (name MATCHES "^TestCoreRendering")
    target_link_libraries(${name} PRIVATE ProxyImagesRendering)
  endif ()
  # TestCoreColorModel*: the VTK-free colour-model maths (Model/Core).
  if (name MATCHES "^TestCoreColorModel")
    target_link_libraries(${name} PRIVATE ProxyImagesColorModelCore)
  endif ()
  # TestColorModel*: the colour-model filters (ProxyImages::Model) with the bundle I/O.
  if (name MATCHES "^TestColorModel" AND TARGET ProxyImages::Model)
    target_link_libraries(${name} PRIVATE ProxyImages::Model ProxyImages::IO VTK::IOCore
      PkgConfig::OIIO)
  endif ()
  # TestContract*: the proxy data contract (names, camera enum, field-data reader and writer).
  if (name MATCHES "^TestContract" AND TARGET ProxyImages::Contract)
    target_link_libraries(${name} PRIVATE ProxyImages::Contract ProxyImagesColorModelCore)
    target_compile_definitions(${name} PRIVATE
      PROXYIMAGES_CONTRACT_DIR="${PROJECT_SOURCE_DIR}/Contract")
  endif ()
  # TestRepresentationCompositingDepth: the representation module's IceT depth helper (no GL).
  if (name STREQUAL "TestRepresentationCompositingDepth" AND TARGET ProxyImages::Representations)
    target_link_libraries(${name} PRIVATE ProxyImages::Representations VTK::RenderingOpenGL2)
  endif ()
  # TestGeneratorAdaptiveIntervals: PSNR of the interval-centre rebuild (ImageMetrics.h).
  if (name STREQUAL "TestGeneratorAdaptiveIntervals")
    target_link_libraries(${name} PRIVATE PkgConfig::OIIO)
  endif ()
  add_test(NAME cxx.${name} COMMAND ${name})
  set_tests_properties(cxx.${name} PROPERTIES
    ENVIRONMENT "PROXYIMAGES_DATA=${PROXYIMAGES_DATA_DIR};PROXYIMAGES_TEST_OUTPUT=${PROXYIMAGES_TEST_OUTPUT}"
    TIMEOUT 600)
endforeach ()

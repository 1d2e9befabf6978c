# The pass library (Rendering/Core): VTK-free, plain OpenGL 3.3 core through libepoxy, used by
# the ParaView mapper (Representations/) and the headless renderer (Rendering/Headless).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

# The GLSL files beside the library, embedded as raw strings (re-generated when one changes).
# Every .glsl file beside the library (a new pass's shader needs no CMake edit).
file(GLOB proxy_shader_paths CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Core/Shaders/*.glsl")
# The camera-model constants shared with C++ (the data contract).
set(camera_models "${PROJECT_SOURCE_DIR}/Contract/ProxyCameraModels.glsl")
if (EXISTS "${camera_models}")
  list(APPEND proxy_shader_paths "${camera_models}")
endif ()
set(generated "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(body "")
set(count 0)
foreach (path IN LISTS proxy_shader_paths)
  file(READ "${path}" text)
  get_filename_component(name "${path}" NAME)
  string(APPEND body "  { \"${name}\", R\"PXGLSL(${text})PXGLSL\" },\n")
  math(EXPR count "${count} + 1")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${path}")
endforeach ()
file(WRITE "${generated}/ProxyShaderSources.h.in"
  "// Generated from Rendering/Core/Shaders by Rendering/CMakeLists.txt.\n#pragma once\n"
  "namespace proxyimages { namespace render {\n"
  "struct ProxyShaderFile { const char* Name; const char* Text; };\n"
  "static const ProxyShaderFile ProxyShaderFiles[] = {\n${body}};\n"
  "static const int ProxyShaderCount = ${count};\n} }\n")
configure_file("${generated}/ProxyShaderSources.h.in" "${generated}/ProxyShaderSources.h" COPYONLY)

# Every pass in Core/Passes (a new pass's files need no CMake edit).
file(GLOB pass_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Core/Passes/*.cxx")
add_library(ProxyImagesRendering STATIC
  Core/GLObjects.cxx
  Core/GLStateGuard.cxx
  Core/ShaderLibrary.cxx
  Core/ProxySet.cxx
  Core/ProxyGeometry.cxx
  Core/FrameContext.cxx
  Core/PassGraph.cxx
  Core/ProxyRenderer.cxx
  Core/ViewSelection.cxx
  Core/SegmentOccupancy.cxx
  Core/SegmentSlots.cxx
  ${pass_sources})
target_include_directories(ProxyImagesRendering
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Core"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core/Passes" "${generated}")
target_link_libraries(ProxyImagesRendering PUBLIC ProxyImagesCore ProxyImagesColorModelCore
  PkgConfig::EPOXY)
set_target_properties(ProxyImagesRendering PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The proxy image data set -> ProxySet import (VTK side), shared by both clients; the field data
# is read by the contract module (ProxyImages::Contract, Contract/ProxyFieldData.h), defined
# later by the plugin build (the name is resolved at generate time).
# ... and the FrameView from VTK's camera and lights (VtkFrameView).
add_library(ProxyImagesProxySetImport STATIC ProxySetImport.cxx VtkFrameView.cxx)
target_include_directories(ProxyImagesProxySetImport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ProxyImagesProxySetImport PUBLIC ProxyImagesRendering
  ProxyImages::Contract VTK::CommonDataModel VTK::RenderingCore)
set_target_properties(ProxyImagesProxySetImport PROPERTIES POSITION_INDEPENDENT_CODE ON)

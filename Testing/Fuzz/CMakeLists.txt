# The reader's libFuzzer target. Configured only with -DPROXYIMAGES_FUZZ=ON and clang (see
# scripts/fuzz-reader.sh); it is not part of the default build or of ctest.
find_package(OpenEXR 3.1 REQUIRED CONFIG)
add_executable(fuzz_bundle_reader fuzz_bundle_reader.cxx)
target_link_libraries(fuzz_bundle_reader PRIVATE ProxyImages::IO VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel OpenEXR::OpenEXR)
target_compile_options(fuzz_bundle_reader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_bundle_reader PRIVATE -fsanitize=fuzzer)

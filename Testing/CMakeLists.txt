# Test tiers (Documentation/architecture.md): C++ maths and filter tests, pvpython tests.
set(PROXYIMAGES_PLUGIN_FILE "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/ProxyImages/ProxyImages.so")
set(PROXYIMAGES_DATA_DIR "${CMAKE_BINARY_DIR}/data")
set(PROXYIMAGES_TEST_OUTPUT "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${PROXYIMAGES_TEST_OUTPUT}")
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(GUI)
add_subdirectory(Benchmarks)

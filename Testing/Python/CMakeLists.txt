# Every Test*.py here runs under pvpython in Xvfb (ParaView 5.11 is built for X). Files named
# TestBatch*.py run under pvbatch, and TestMPI*.py under mpiexec -np 2 pvbatch.
find_program(XVFB_RUN xvfb-run REQUIRED)
find_program(PVPYTHON pvpython REQUIRED)
find_program(PVBATCH pvbatch REQUIRED)
find_program(MPIEXEC_PROG mpiexec)
file(GLOB py_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.py")
# `xvfb-run -a` alone races when ctest starts several tests at once (two servers pick the same
# free display). Each test starts its search for a free display at a number of its own.
set(display 150)
foreach (src IN LISTS py_tests)
  get_filename_component(name "${src}" NAME_WE)
  math(EXPR display "${display} + 7")
  set(xvfb ${XVFB_RUN} -a -n ${display} -s "-screen 0 1280x1024x24")
  if (name MATCHES "^TestMPI")
    set(cmd ${xvfb} ${MPIEXEC_PROG} --allow-run-as-root --oversubscribe -np 2 ${PVBATCH} --force-offscreen-rendering "${src}")
  elseif (name MATCHES "^TestBatch")
    set(cmd ${xvfb} ${PVBATCH} "${src}")
  else ()
    set(cmd ${xvfb} ${PVPYTHON} --force-offscreen-rendering "${src}")
  endif ()
  add_test(NAME py.${name} COMMAND ${cmd})
  set_tests_properties(py.${name} PROPERTIES
    ENVIRONMENT "PROXYIMAGES_PLUGIN=${PROXYIMAGES_PLUGIN_FILE};PROXYIMAGES_DATA=${PROXYIMAGES_DATA_DIR};PROXYIMAGES_TEST_OUTPUT=${PROXYIMAGES_TEST_OUTPUT};PROXYIMAGES_SOURCE=${PROJECT_SOURCE_DIR};PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
    TIMEOUT 900)
endforeach ()

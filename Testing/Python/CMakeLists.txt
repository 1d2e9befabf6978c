# Every Test*.py here runs under pvpython in Xvfb (ParaView 5.11 is built for X). Files named
# TestBatch*.py run under pvbatch, and TestMPI*.py under mpiexec -np 2 pvbatch.
find_program(XVFB Xvfb REQUIRED)
find_program(PVPYTHON pvpython REQUIRED)
find_program(PVBATCH pvbatch REQUIRED)
find_program(MPIEXEC_PROG mpiexec)
file(GLOB py_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.py")
# Each test gets its own Xvfb through scripts/xvfb-exec.sh (Xvfb -displayfd picks a free display
# atomically; `xvfb-run -a` raced when ctest started several tests at once).
set(xvfb "${PROJECT_SOURCE_DIR}/scripts/xvfb-exec.sh")
foreach (src IN LISTS py_tests)
  get_filename_component(name "${src}" NAME_WE)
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

# Scale-out (issue 7): the serial references are a fixture of the distributed tests, which also
# run on 3 ranks; the client-server test starts its own pvserver and must stop it in time.
if (TEST py.TestScaleOutSerialReference AND TEST py.TestMPIScaleOut)
  set_tests_properties(py.TestScaleOutSerialReference PROPERTIES FIXTURES_SETUP scaleout_reference)
  add_test(NAME py.TestMPIScaleOut_np3 COMMAND ${xvfb} ${MPIEXEC_PROG} --allow-run-as-root
    --oversubscribe -np 3 ${PVBATCH} --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestMPIScaleOut.py")
  get_test_property(py.TestMPIScaleOut ENVIRONMENT scaleout_env)
  set_tests_properties(py.TestMPIScaleOut_np3 PROPERTIES ENVIRONMENT "${scaleout_env}" TIMEOUT 900)
  set_tests_properties(py.TestMPIScaleOut py.TestMPIScaleOut_np3 PROPERTIES
    FIXTURES_REQUIRED scaleout_reference)
endif ()
foreach (name IN ITEMS TestClientServerProxies TestClientServerCameraSet)
  if (TEST py.${name})
    set_tests_properties(py.${name} PROPERTIES TIMEOUT 300)
  endif ()
endforeach ()

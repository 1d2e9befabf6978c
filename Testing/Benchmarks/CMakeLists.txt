# Accuracy against time (issue 6, scripts/bench.sh): the quick mode as a smoke test. It checks that
# the report is produced and well formed (CSV columns, no NaN, markdown, plots), not the timings.
# The recommender is tested on a small synthetic table with a known answer.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(bench_out "${PROXYIMAGES_TEST_OUTPUT}/accuracy_vs_time")
add_test(NAME bench.AccuracyVsTimeQuick
  COMMAND "${PROJECT_SOURCE_DIR}/scripts/xvfb-exec.sh" ${PVPYTHON} --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/accuracy_vs_time.py" --quick --check
          --plugin "${PROXYIMAGES_PLUGIN_FILE}" --data "${PROXYIMAGES_DATA_DIR}" --out "${bench_out}")
set_tests_properties(bench.AccuracyVsTimeQuick PROPERTIES TIMEOUT 600
  ENVIRONMENT "PROXYIMAGES_SOURCE=${PROJECT_SOURCE_DIR}")
# The smoke test cannot pass on a failure: without the MNI152 data, and with a stage that
# raises (the colour-model stage, forced), the run exits non-zero and says why.
set(avt_cmd "${PROJECT_SOURCE_DIR}/scripts/xvfb-exec.sh|${PVPYTHON}|--force-offscreen-rendering|${CMAKE_CURRENT_SOURCE_DIR}/accuracy_vs_time.py|--quick|--check|--plugin|${PROXYIMAGES_PLUGIN_FILE}")
add_test(NAME bench.AccuracyVsTimeFailsWithoutMNI152
  COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${avt_cmd}|--data|${bench_out}_nodata|--out|${bench_out}_nodata"
    "-DEXPECT_RE=MNI152 missing" "-DENV=PROXYIMAGES_SOURCE=${PROJECT_SOURCE_DIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
add_test(NAME bench.AccuracyVsTimeFailsOnStageError
  COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${avt_cmd}|--data|${PROXYIMAGES_DATA_DIR}|--datasets|Asymmetric Blobs|--out|${bench_out}_fail"
    "-DEXPECT_RE=failed: colour model on Asymmetric Blobs: forced failure"
    "-DENV=PROXYIMAGES_SOURCE=${PROJECT_SOURCE_DIR}|PROXYIMAGES_BENCH_FAIL_STAGE=colour model"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
set_tests_properties(bench.AccuracyVsTimeFailsWithoutMNI152 bench.AccuracyVsTimeFailsOnStageError
  PROPERTIES TIMEOUT 900)
add_test(NAME bench.RecommenderSyntheticTable
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/accuracy_report.py" --self-test)

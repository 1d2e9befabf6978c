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
add_test(NAME bench.RecommenderSyntheticTable
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/accuracy_report.py" --self-test)

# Runs a command that must fail: a non-zero exit code and output matching EXPECT_RE.
#   cmake -DCOMMAND="a|b|c" -DEXPECT_RE=regex [-DENV="NAME=VALUE|..."] -P ExpectFailure.cmake
cmake_minimum_required(VERSION 3.13)
string(REPLACE "|" ";" command "${COMMAND}")
string(REPLACE "|" ";" env "${ENV}")
execute_process(COMMAND "${CMAKE_COMMAND}" -E env ${env} ${command}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 900)
message("exit: ${rc}\n--- output ---\n${out}${err}--------------")
if (rc STREQUAL "0" OR NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "expected a non-zero exit code, got '${rc}'")
endif ()
if (NOT "${out}${err}" MATCHES "${EXPECT_RE}")
  message(FATAL_ERROR "the output does not say '${EXPECT_RE}'")
endif ()

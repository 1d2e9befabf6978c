# Runs one GUI check: `paraview --script=SCRIPT --exit` under its own Xvfb. Passes only when the
# GUI exits 0, prints OK, and prints none of BAD ('|'-separated) nor a Python traceback.
cmake_minimum_required(VERSION 3.13)
execute_process(COMMAND "${XVFB}" "${GUI}" "--script=${SCRIPT}" --exit
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 280)
set(all "${out}${err}")
message("exit: ${rc}\n--- output ---\n${all}--------------")
if (NOT rc STREQUAL "0")
  message(FATAL_ERROR "the GUI exited with '${rc}'")
endif ()
string(REPLACE "|" ";" bad "${BAD}")
foreach (marker IN LISTS bad ITEMS "Traceback")
  if (all MATCHES "${marker}")
    message(FATAL_ERROR "the GUI check reported '${marker}'")
  endif ()
endforeach ()
if (NOT all MATCHES "${OK}")
  message(FATAL_ERROR "the GUI check never said '${OK}' (did the script run?)")
endif ()

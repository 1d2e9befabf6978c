# Runs proxyimages-render once without a display (DISPLAY unset: no X server is used) and checks
# the result. Variables (cmake -D...):
#   EXE           the program
#   ARGS          its arguments, separated by '|'
#   EXPECT_RC     0 (success) or "nonzero"
#   STDOUT_RE / STDERR_RE   regular expressions the output must match (optional)
#   FILES         'path=WxH' entries separated by '|': PNGs that must exist with that size
#                 ('path=any': must exist, non-empty); removed before the run
#   ABSENT        paths separated by '|' that must not exist after the run (removed before)
#   ENV           NAME=VALUE entries separated by '|' set for the program
cmake_minimum_required(VERSION 3.13)
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "|" ";" files "${FILES}")
string(REPLACE "|" ";" absent "${ABSENT}")
string(REPLACE "|" ";" env "${ENV}")
foreach (entry IN LISTS files absent)
  string(REGEX REPLACE "=.*$" "" path "${entry}")
  file(REMOVE "${path}")
endforeach ()

execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${env} "${EXE}" ${args}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  TIMEOUT 300)
message("command: ${EXE} ${args}\nexit: ${rc}\n--- stdout ---\n${out}--- stderr ---\n${err}--------------")

set(failures "")
if (EXPECT_RC STREQUAL "nonzero")
  if (rc STREQUAL "0" OR NOT rc MATCHES "^[0-9]+$")
    list(APPEND failures "expected a non-zero exit code, got '${rc}'")
  endif ()
elseif (NOT rc STREQUAL "${EXPECT_RC}")
  list(APPEND failures "expected exit code ${EXPECT_RC}, got '${rc}'")
endif ()
if (DEFINED STDOUT_RE AND NOT out MATCHES "${STDOUT_RE}")
  list(APPEND failures "stdout does not match '${STDOUT_RE}'")
endif ()
if (DEFINED STDERR_RE AND NOT err MATCHES "${STDERR_RE}")
  list(APPEND failures "stderr does not match '${STDERR_RE}'")
endif ()
if (NOT EXPECT_RC STREQUAL "0")
  # A failure is reported on one line: "proxyimages-render: error: ...".
  string(REGEX MATCHALL "proxyimages-render: error: " lines "${err}")
  list(LENGTH lines n)
  if (NOT n EQUAL 1)
    list(APPEND failures "expected exactly one 'proxyimages-render: error:' line, got ${n}")
  endif ()
endif ()
foreach (entry IN LISTS files)
  string(REGEX REPLACE "=.*$" "" path "${entry}")
  string(REGEX REPLACE "^.*=" "" size "${entry}")
  if (NOT EXISTS "${path}")
    list(APPEND failures "missing output ${path}")
    continue()
  endif ()
  file(SIZE "${path}" bytes)
  if (bytes EQUAL 0)
    list(APPEND failures "empty output ${path}")
  elseif (NOT size STREQUAL "any")
    # PNG: signature (8 bytes), IHDR length and type (8), width and height (4 + 4, big-endian).
    file(READ "${path}" sig HEX LIMIT 8)
    file(READ "${path}" ihdr HEX OFFSET 16 LIMIT 8)
    if (NOT sig STREQUAL "89504e470d0a1a0a")
      list(APPEND failures "${path} is not a PNG")
    else ()
      string(SUBSTRING "${ihdr}" 0 8 wh)
      string(SUBSTRING "${ihdr}" 8 8 hh)
      math(EXPR w "0x${wh}")
      math(EXPR h "0x${hh}")
      if (NOT "${w}x${h}" STREQUAL "${size}")
        list(APPEND failures "${path} is ${w}x${h}, expected ${size}")
      endif ()
    endif ()
  endif ()
endforeach ()
foreach (path IN LISTS absent)
  if (EXISTS "${path}")
    list(APPEND failures "${path} should not exist")
  endif ()
endforeach ()
if (failures)
  string(REPLACE ";" "\n  " text "${failures}")
  message(FATAL_ERROR "FAILED:\n  ${text}")
endif ()
message("passed")

# `systemd-analyze verify` on packaging/systemd/noodlepan-player.service (issue 21), offline.
# verify exits 0 on a misspelt key or a bad value (it only warns), so any output is a failure.
# The unit's ExecStart names the installed /usr/bin/player, which verify requires to exist: the
# copy checked here runs this build's player instead, and drops the man page link (which verify
# checks with `man`, and the build does not install).
# -DANALYZE=systemd-analyze -DUNIT=the unit -DPLAYER=built player -DWORK=a scratch directory
file(MAKE_DIRECTORY "${WORK}")
file(READ "${UNIT}" text)
string(FIND "${text}" "ExecStart=/usr/bin/player " at)
if(at EQUAL -1)
  message(FATAL_ERROR "${UNIT}: no 'ExecStart=/usr/bin/player ...' line")
endif()
string(REPLACE "ExecStart=/usr/bin/player " "ExecStart=${PLAYER} " text "${text}")
string(REPLACE "man:player(1) " "" text "${text}")

function(verify file expect_clean)
  execute_process(COMMAND "${ANALYZE}" verify "${file}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect_clean AND (NOT rc EQUAL 0 OR NOT "${out}${err}" STREQUAL ""))
    message(FATAL_ERROR "systemd-analyze verify ${file}: exit ${rc}\n${out}${err}")
  endif()
  if(NOT expect_clean AND rc EQUAL 0 AND "${out}${err}" STREQUAL "")
    message(FATAL_ERROR "systemd-analyze verify passed a unit with a misspelt key: this check cannot fail")
  endif()
endfunction()

file(WRITE "${WORK}/noodlepan-player.service" "${text}")
verify("${WORK}/noodlepan-player.service" TRUE)
# The check itself: the same unit with one key misspelt must not pass.
string(REPLACE "\nRestart=" "\nRestrt=" broken "${text}")
file(WRITE "${WORK}/broken/noodlepan-player.service" "${broken}")
verify("${WORK}/broken/noodlepan-player.service" FALSE)
message(STATUS "systemd-analyze verify: ${UNIT} is clean")

# One capture of the GPS regression corpus (tests/data/gps/corpus): `navtool
# decode` must print exactly <capture>.chk (stdout then stderr). After an
# intended change of the output, scripts/regen-gps-expected rewrites the
# .chk files, to be reviewed in the diff.
# -DNAVTOOL=... -DDIR=<corpus> -DCAPTURE=<file name> -DOUT=<scratch dir>
set(args decode)
if(CAPTURE MATCHES "\\.navlog$")
  list(APPEND args --log)
endif()
execute_process(COMMAND ${NAVTOOL} ${args} ${CAPTURE} WORKING_DIRECTORY ${DIR}
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "navtool decode ${CAPTURE} failed (${status}): ${err}")
endif()
file(READ ${DIR}/${CAPTURE}.chk expected)
if(NOT "${out}${err}" STREQUAL "${expected}")
  file(WRITE ${OUT}/${CAPTURE}.out "${out}${err}")
  message(FATAL_ERROR "navtool decode ${CAPTURE} differs from its expected output:\n"
          "  diff ${DIR}/${CAPTURE}.chk ${OUT}/${CAPTURE}.out\n"
          "If the change is intended, run scripts/regen-gps-expected and review the diff.")
endif()

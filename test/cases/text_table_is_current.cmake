# cases_text_table_is_current: the "text held?" table printed by
# `prove-cases --text-table CERTS` (from the case registry's text fields and
# the stored certificates) must appear verbatim in DOC (doc/cases.md).
# prove-cases fails by itself if a case is in no certificate or a registry
# entry names a text variant that is not stored.
execute_process(COMMAND ${PROVER} --text-table ${CERTS} RESULT_VARIABLE rc OUTPUT_VARIABLE table ERROR_VARIABLE err)
message(STATUS "${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "prove-cases --text-table failed (exit status ${rc})")
endif()
file(READ ${DOC} cases_md)
string(FIND "${cases_md}" "${table}" at)
if(at EQUAL -1)
  file(WRITE ${OUT} "${table}")
  message(FATAL_ERROR "doc/cases.md does not hold the text table prove-cases prints now (${OUT}); replace the "
                      "table under \"The text, computed\" with `build/bin/prove-cases --text-table doc/proofs/certificates`")
endif()
message(STATUS "doc/cases.md: the text table is current")

# Fails unless README.md contains readme_sample.cpp from its first #include line to its end.
file(READ "${SAMPLE}" sample)
file(READ "${README}" readme)
string(FIND "${sample}" "#include" start)
string(SUBSTRING "${sample}" ${start} -1 body)
string(FIND "${readme}" "${body}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md does not contain examples/readme_sample.cpp verbatim; copy it over")
endif()

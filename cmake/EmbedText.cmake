# cmake -DINPUT=file -DOUTPUT=file.cpp -DNAME=symbol -P EmbedText.cmake
# Writes OUTPUT defining `const char* NAME()` (in namespace zipit::detail) that returns the text
# of INPUT, so a template kept in the repository as a real file (HTML/JS) is built into the
# library. The text is cut into raw string literals of at most 8000 bytes (compilers limit one
# literal's length); INPUT must be ASCII so a cut never splits a character.
file(READ "${INPUT}" text)
string(LENGTH "${text}" length)
set(chunks "")
set(pos 0)
while(pos LESS length)
  string(SUBSTRING "${text}" ${pos} 8000 piece)
  string(APPEND chunks "R\"zipit_embed(${piece})zipit_embed\"\n")
  math(EXPR pos "${pos} + 8000")
endwhile()
if(chunks STREQUAL "")
  set(chunks "\"\"")
endif()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by cmake/EmbedText.cmake: edit that file, not this one.\n"
  "namespace zipit::detail {\n"
  "const char* ${NAME}() {\n  return\n${chunks};\n}\n"
  "} // namespace zipit::detail\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")

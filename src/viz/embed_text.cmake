# cmake -DIN=file -DOUT=file.inc -P embed_text.cmake: IN as one C++ raw string literal (for
# #include inside an expression). Fails if IN contains the literal's closing delimiter.
file(READ "${IN}" text)
string(FIND "${text}" ")porca_embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw string delimiter )porca_embed\"")
endif()
file(WRITE "${OUT}" "R\"porca_embed(${text})porca_embed\"\n")

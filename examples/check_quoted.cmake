# cmake -DDOC=README.md -DFILES=a.cpp|b.cpp -P check_quoted.cmake
# Fails unless DOC contains each file's text verbatim (README.md quotes the examples).
cmake_minimum_required(VERSION 3.25)
file(READ ${DOC} _doc)
string(REPLACE "|" ";" _files "${FILES}")
foreach(_f IN LISTS _files)
  file(READ ${_f} _text)
  string(FIND "${_doc}" "${_text}" _at)
  if(_at EQUAL -1)
    message(FATAL_ERROR "${DOC} does not quote ${_f} as it is: copy the file into its code block")
  endif()
endforeach()
message(STATUS "${DOC} quotes ${FILES}")

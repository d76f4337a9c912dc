# cmake -P script (cmake/packaging.cmake): a help2man include file with one
# section per subcommand of `VKPHONG --help`, holding that command's --help
# verbatim (roff no-fill), so the man page documents every option.
execute_process(COMMAND ${VKPHONG} --help OUTPUT_VARIABLE top RESULT_VARIABLE r)
if(NOT r EQUAL 0)
  message(FATAL_ERROR "${VKPHONG} --help failed")
endif()
string(REGEX MATCH "commands:\n(.*)\n\n" section "${top}")
string(REGEX MATCHALL "\n  [a-z]+ " names "\n${CMAKE_MATCH_1}")
set(text "")
foreach(name IN LISTS names)
  string(STRIP "${name}" name)
  execute_process(COMMAND ${VKPHONG} ${name} --help OUTPUT_VARIABLE help RESULT_VARIABLE r)
  if(NOT r EQUAL 0)
    message(FATAL_ERROR "${VKPHONG} ${name} --help failed")
  endif()
  string(REPLACE "\\" "\\e" help "${help}")
  string(REPLACE "-" "\\-" help "${help}")  # a minus sign (options, to copy), not a hyphen
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" help "${help}")
  string(TOUPPER "${name}" upper)
  string(APPEND text "[COMMAND: ${upper}]\n.nf\n${help}.fi\n\n")
endforeach()
file(WRITE ${OUT} "${text}")

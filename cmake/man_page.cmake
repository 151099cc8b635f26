# cmake -DPROGRAM=... -DNAME=... -DSUMMARY=... -DHELP2MAN=... -DOUT=page.1.gz -P man_page.cmake
# A manual page from the program's own --help and --version (help2man). For a program with
# subcommands (CLI11's "Subcommands:" list in --help), a COMMANDS section holds each
# subcommand's --help verbatim, so the page says exactly what the program does.
get_filename_component(_dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${_dir})
set(ENV{QT_QPA_PLATFORM} offscreen)
execute_process(COMMAND ${PROGRAM} --help OUTPUT_VARIABLE _help RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --help failed (${_rc})")
endif()

# roff-safe preformatted text: backslashes escaped, a leading . or ' neutralised, and a leading
# [ too (help2man would read "[Option Group: ...]" as the start of an include section)
function(_roff_verbatim text outVar)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'[])" "\\1\\\\&\\2" text "${text}")
  set(${outVar} ".nf\n${text}\n.fi\n" PARENT_SCOPE)
endfunction()

set(_include ${_dir}/${NAME}.h2m)
set(_text "")
string(FIND "${_help}" "\nSubcommands:\n" _at)
if(_at GREATER -1)
  string(SUBSTRING "${_help}" ${_at} -1 _list)
  string(FIND "${_list}" "\n\n" _end)  # the list ends at the first blank line
  string(SUBSTRING "${_list}" 0 ${_end} _list)
  string(REGEX MATCHALL "\n  [a-z][a-z-]*" _subs "${_list}")
  string(APPEND _text "\n[COMMANDS]\n")
  foreach(_sub IN LISTS _subs)
    string(STRIP "${_sub}" _sub)
    execute_process(COMMAND ${PROGRAM} ${_sub} --help OUTPUT_VARIABLE _subHelp RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "${PROGRAM} ${_sub} --help failed (${_rc})")
    endif()
    _roff_verbatim("${_subHelp}" _body)
    string(APPEND _text ".SS \"${NAME} ${_sub}\"\n${_body}")
  endforeach()
endif()
string(APPEND _text "\n[SEE ALSO]\n.BR heavelab (1),\n.BR heavelab-cli (1).\n"
       "The manual: /usr/share/doc/heavelab/ (README.md and the pages it links).\n")
file(WRITE ${_include} "${_text}")

set(_page ${_dir}/${NAME}.1)
execute_process(
  COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1 --name=${SUMMARY}
          --include=${_include} --output=${_page} ${PROGRAM}
  RESULT_VARIABLE _rc ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "help2man ${PROGRAM}: ${_err}")
endif()
execute_process(COMMAND gzip -9 -n -f ${_page} RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "gzip ${_page} failed")
endif()

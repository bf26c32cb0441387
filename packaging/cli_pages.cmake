# gaitstudio-cli's shell integration, generated from its CLI11 definition:
# a man page per subcommand (gaitstudio-cli-<sub>[-<subsub>].1.gz in OUTDIR) and the bash
# completion script COMPLETION.
#   cmake -DPROGRAM=gaitstudio-cli -DVERSION=x.y.z [-DHELP2MAN=path] -DOUTDIR=dir
#         -DCOMPLETION=file -DMANPAGE=manpage.cmake -DSTAMP=file -P cli_pages.cmake
cmake_minimum_required(VERSION 3.25)
foreach(var PROGRAM VERSION OUTDIR COMPLETION MANPAGE STAMP)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "cli_pages.cmake: ${var} not set")
    endif()
endforeach()

execute_process(COMMAND "${PROGRAM}" --list-subcommands OUTPUT_VARIABLE list RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} --list-subcommands failed: ${rc}")
endif()
file(REMOVE_RECURSE "${OUTDIR}")
file(MAKE_DIRECTORY "${OUTDIR}")
string(REPLACE ";" "," list "${list}")
string(REPLACE "\n" ";" lines "${list}")
foreach(line IN LISTS lines)
    if(line STREQUAL "")
        continue()
    endif()
    string(FIND "${line}" "\t" tab)
    string(SUBSTRING "${line}" 0 ${tab} sub)
    math(EXPR start "${tab} + 1")
    string(SUBSTRING "${line}" ${start} -1 summary)
    string(REPLACE " " "-" suffix "${sub}")
    set(name "gaitstudio-cli-${suffix}")
    execute_process(
        COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=${PROGRAM}" "-DNAME=${name}"
                "-DSUMMARY=${summary}" "-DVERSION=${VERSION}" "-DHELP2MAN=${HELP2MAN}"
                "-DSUBCOMMAND=${sub}" "-DOUT=${OUTDIR}/${name}.1.gz" -P "${MANPAGE}"
        RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "man page ${name} failed")
    endif()
endforeach()

execute_process(COMMAND "${PROGRAM}" --bash-completion OUTPUT_FILE "${COMPLETION}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} --bash-completion failed: ${rc}")
endif()
file(TOUCH "${STAMP}")

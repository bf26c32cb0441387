# Writes the gzipped man page OUT (section 1) of PROGRAM from its --help, or of one of its
# subcommands from `PROGRAM SUBCOMMAND --help` (SUBCOMMAND "robot status": page NAME).
#   cmake -DPROGRAM=exe -DNAME=name -DSUMMARY=text -DVERSION=x.y.z [-DHELP2MAN=path]
#         [-DSUBCOMMAND=words] -DOUT=x.1.gz -P manpage.cmake
# With help2man the page has its usual sections; without it, a plain page holds the --help text.
cmake_minimum_required(VERSION 3.25)
foreach(var PROGRAM NAME SUMMARY VERSION OUT)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "manpage.cmake: ${var} not set")
    endif()
endforeach()

# The studio builds its QApplication before it parses --help.
set(ENV{QT_QPA_PLATFORM} offscreen)
get_filename_component(dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${dir}")
string(REGEX REPLACE "\\.gz$" "" page "${OUT}")

set(help_option --help)
set(sub_args)
if(DEFINED SUBCOMMAND AND NOT SUBCOMMAND STREQUAL "")
    set(help_option "${SUBCOMMAND} --help")
    separate_arguments(sub_args UNIX_COMMAND "${SUBCOMMAND}")
endif()

if(HELP2MAN)
    execute_process(
        COMMAND "${HELP2MAN}" --no-info --section=1 --version-string=${VERSION}
                "--help-option=${help_option}"
                "--name=${SUMMARY}" "--source=Gait Studio"
                "--output=${page}" "${PROGRAM}"
        RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "help2man ${PROGRAM} ${SUBCOMMAND} failed: ${rc}")
    endif()
    if(sub_args)
        # help2man names the page after the program: name it after the subcommand.
        get_filename_component(exe "${PROGRAM}" NAME)
        string(TOUPPER "${exe}" exe_upper)
        string(TOUPPER "${NAME}" name_upper)
        string(REPLACE "-" "\\-" exe_roff "${exe}")
        string(REPLACE "-" "\\-" name_roff "${NAME}")
        file(READ "${page}" text)
        string(REPLACE ".TH ${exe_upper} " ".TH ${name_upper} " text "${text}")
        string(REPLACE "${exe_roff} \\- " "${name_roff} \\- " text "${text}")
        string(REPLACE "\n${exe} \\- " "\n${NAME} \\- " text "${text}")
        file(WRITE "${page}" "${text}")
    endif()
else()
    execute_process(COMMAND "${PROGRAM}" ${sub_args} --help OUTPUT_VARIABLE help
                    RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${PROGRAM} --help failed: ${rc}")
    endif()
    string(REPLACE "${PROGRAM}" "${NAME}" help "${help}")
    # roff: escape backslashes, keep lines starting with . or ' literal.
    string(REPLACE "\\" "\\e" help "${help}")
    string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" help "${help}")
    string(TOUPPER "${NAME}" upper)
    string(REPLACE "-" "\\-" name_roff "${NAME}")
    file(WRITE "${page}"
         ".TH ${upper} 1 \"\" \"gaitstudio ${VERSION}\" \"User Commands\"\n"
         ".SH NAME\n${name_roff} \\- ${SUMMARY}\n"
         ".SH DESCRIPTION\n.nf\n${help}.fi\n")
endif()

# gzip -n: no name or time stamp, so the page is the same on every build.
file(REMOVE "${OUT}")
execute_process(COMMAND gzip -9n "${page}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip ${page} failed: ${rc}")
endif()

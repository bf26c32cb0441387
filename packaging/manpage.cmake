# Writes the gzipped man page OUT (section 1) of PROGRAM from its --help.
#   cmake -DPROGRAM=exe -DNAME=name -DSUMMARY=text -DVERSION=x.y.z [-DHELP2MAN=path] -DOUT=x.1.gz
#         -P manpage.cmake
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

if(HELP2MAN)
    execute_process(
        COMMAND "${HELP2MAN}" --no-info --section=1 --version-string=${VERSION}
                "--name=${SUMMARY}" "--source=Gait Studio"
                "--output=${page}" "${PROGRAM}"
        RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "help2man ${PROGRAM} failed: ${rc}")
    endif()
else()
    execute_process(COMMAND "${PROGRAM}" --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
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

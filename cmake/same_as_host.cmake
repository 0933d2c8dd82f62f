# ctest script: runs one `sljit` command with the host (x86-64) sljit and with the AArch64 one
# under qemu, and fails unless both print the same bytes and exit alike. CSV floats are printed
# with %.9g, which round-trips a float, so equal text means bitwise-equal results.
#   cmake -DHOST_SLJIT=… -DTARGET_SLJIT=… -DEMULATOR=… -DARGS=run;FILE.sl;… -P same_as_host.cmake
# Prints "same_as_host: skipped" (the test's SKIP_REGULAR_EXPRESSION) when the host itself
# refuses the command and AArch64 refuses it alike: agreement, but nothing was computed.
cmake_policy(SET CMP0007 NEW) # list() keeps empty elements (blank CSV lines count)
foreach(var HOST_SLJIT TARGET_SLJIT EMULATOR ARGS)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "same_as_host.cmake: -D${var}=… is missing")
    endif()
endforeach()

execute_process(COMMAND ${HOST_SLJIT} ${ARGS}
    OUTPUT_VARIABLE host_out ERROR_VARIABLE host_err RESULT_VARIABLE host_status)
execute_process(COMMAND ${EMULATOR} ${TARGET_SLJIT} ${ARGS}
    OUTPUT_VARIABLE target_out ERROR_VARIABLE target_err RESULT_VARIABLE target_status)

# The AArch64 build is the core only (no OpenImageIO), so a texture, environment or shadow
# lookup warns there that it has no texture service, while the host warns that the file is
# missing or unnamed: both use the fill value, so those warning lines are left out of the
# comparison; every other line counts.
foreach(side host target)
    string(REGEX REPLACE "sljit run: warning: [^\n]*(texture|environment|shadow)[^\n]*\n" ""
        ${side}_err "${${side}_err}")
endforeach()

if(host_status STREQUAL target_status AND host_out STREQUAL target_out
   AND host_err STREQUAL target_err)
    if(NOT host_status EQUAL 0)
        message("same_as_host: skipped, the host refuses it too (exit ${host_status}):\n${host_err}")
    endif()
    return()
endif()

# Show where they part. Brackets are swapped out first: CMake does not split a list at a
# semicolon inside [ ], and the CSV header has Ci[0].
foreach(side host target)
    string(REGEX REPLACE "[][]" "'" text "${${side}_out}")
    string(REPLACE "\n" ";" ${side}_lines "${text}")
    list(LENGTH ${side}_lines ${side}_count)
endforeach()
set(line 0)
while(line LESS host_count AND line LESS target_count)
    list(GET host_lines ${line} host_line)
    list(GET target_lines ${line} target_line)
    if(NOT host_line STREQUAL target_line)
        message("first difference, line ${line}:\n  host:    ${host_line}\n  aarch64: ${target_line}")
        break()
    endif()
    math(EXPR line "${line} + 1")
endwhile()
message("host: exit ${host_status}, ${host_count} lines, stderr:\n${host_err}")
message("aarch64: exit ${target_status}, ${target_count} lines, stderr:\n${target_err}")
message(FATAL_ERROR "sljit ${ARGS}: AArch64 differs from the host")

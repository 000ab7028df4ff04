# Compiles hw/firmware as freestanding C11 with no floating-point registers and no library headers but the
# compiler's own (stdint.h, stddef.h), then requires an object that needs no symbol from outside.
execute_process(COMMAND ${CC} -print-file-name=include OUTPUT_VARIABLE gcc_include OUTPUT_STRIP_TRAILING_WHITESPACE)
set(object ${WORK_DIR}/fog_selftest_freestanding.o)
execute_process(COMMAND ${CC} -std=c11 -ffreestanding -mgeneral-regs-only -nostdinc -isystem ${gcc_include}
                        -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -O2 -c ${SOURCE} -o ${object}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the firmware does not build freestanding:\n${out}")
endif()
execute_process(COMMAND ${NM} -u ${object} RESULT_VARIABLE rc OUTPUT_VARIABLE undefined ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed: ${err}")
endif()
if(NOT undefined STREQUAL "")
  message(FATAL_ERROR "the freestanding firmware needs outside symbols:\n${undefined}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E echo "freestanding firmware: built with -ffreestanding -mgeneral-regs-only -nostdinc, no undefined symbol")

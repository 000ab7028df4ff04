# verilator --lint-only -Wall over the RTL at each parameter set the bit-exact test and the docs use, and without
# the trim: any warning fails.
foreach(params "-GDAC_BITS=16;-GWORD_BITS=48" "-GDAC_BITS=15;-GWORD_BITS=64" "-GDAC_BITS=12;-GWORD_BITS=40;-GHAS_TRIM=0")
  execute_process(COMMAND ${VERILATOR} --lint-only -Wall --top-module injector_regs ${params} ${SOURCES}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "verilator lint (${params}) failed:\n${out}")
  endif()
  message("lint clean: ${params}")
endforeach()

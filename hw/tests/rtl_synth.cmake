# yosys: generic synthesis of injector_regs (DAC_BITS, the other parameters at their defaults), flattened. Fails on
# any yosys error, on a check warning (undriven or multiply driven nets, combinational loops: check -assert) and on
# any latch cell in the netlist; prints the cell and flip-flop counts that docs/hardware.md records.
set(script "${WORK_DIR}/rtl_synth.ys")
string(REPLACE ";" " " files "${SOURCES}")
file(WRITE ${script} "read_verilog -defer ${files}\n"
                     "chparam -set DAC_BITS ${DAC_BITS} injector_regs\n"
                     "synth -flatten -top injector_regs\n"
                     "check -assert\n"
                     "tee -o ${WORK_DIR}/rtl_synth_stat.txt stat\n")
execute_process(COMMAND ${YOSYS} -q -s ${script} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "yosys synthesis failed:\n${out}")
endif()
file(READ ${WORK_DIR}/rtl_synth_stat.txt stat)
if(stat MATCHES "LATCH|DLATCH|dlatch")
  message(FATAL_ERROR "yosys: the netlist holds latches:\n${stat}")
endif()
string(REGEX MATCH "Number of cells: *([0-9]+)" _ "${stat}")
set(cells ${CMAKE_MATCH_1})
string(REGEX MATCHALL "\\$_[A-Z]*DFF[A-Z0-9_]*_ +[0-9]+" ff_lines "${stat}")
set(ffs 0)
foreach(line ${ff_lines})
  string(REGEX MATCH "[0-9]+$" n "${line}")
  math(EXPR ffs "${ffs} + ${n}")
endforeach()
if(NOT cells OR ffs EQUAL 0)
  message(FATAL_ERROR "yosys: no cell count in the statistics:\n${stat}")
endif()
message("${stat}")
message("injector_regs, DAC_BITS=${DAC_BITS}: ${cells} cells, ${ffs} flip-flops, no latch")

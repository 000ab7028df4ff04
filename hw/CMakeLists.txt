# hw/: the injector RTL and the self-test firmware (docs/hardware.md), with their tests (ctest label `hw`):
#   hw.rtl_bitexact.*   Verilator: the RTL against the C++ injector, every step of 1e7 transit times (two widths)
#   hw.rtl_lint         verilator --lint-only -Wall over every parameter set the tests use
#   hw.rtl_synth        yosys synth -top injector_regs (16-bit DAC): no error, no latch; prints the cell counts
#   hw.firmware_*       the firmware built freestanding (no float, no libc) and its tests under the sanitizers
# A test whose tool is missing prints "SKIPPED: <tool> not found" and ctest reports it skipped (SKIP_REGULAR_EXPRESSION);
# scripts/install-deps installs verilator and yosys.
set(FOGLAB_RTL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/rtl/sigma_delta_injector.v ${CMAKE_CURRENT_SOURCE_DIR}/rtl/injector_regs.v)

find_package(verilator QUIET)
find_program(FOGLAB_VERILATOR verilator)
# The bit-exact testbench, one executable per parameter set: VARIANT "name;DAC_BITS;WORD_BITS".
foreach(variant "n16_w48;16;48" "n15_w64;15;64")
  list(GET variant 0 name)
  list(GET variant 1 dac_bits)
  list(GET variant 2 word_bits)
  if(verilator_FOUND)
    set(tb foglab_injector_rtl_tb_${name})
    add_executable(${tb} ${CMAKE_CURRENT_SOURCE_DIR}/tb/injector_bitexact_tb.cpp)
    verilate(${tb} SOURCES ${FOGLAB_RTL_SOURCES} TOP_MODULE injector_regs PREFIX Vinjector_${name}
             VERILATOR_ARGS -Wall -GDAC_BITS=${dac_bits} -GWORD_BITS=${word_bits} -O3)
    target_include_directories(${tb} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_include_directories(${tb} SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
    target_compile_definitions(${tb} PRIVATE VTOP=Vinjector_${name} "VTOP_HEADER=\"Vinjector_${name}.h\""
                                             TB_DAC_BITS=${dac_bits} TB_WORD_BITS=${word_bits})
    target_compile_features(${tb} PRIVATE cxx_std_20)
    # Warnings on the testbench's own source only (the generated model is Verilator's).
    set(tb_flags -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion)
    if(FOGLAB_WERROR)
      list(APPEND tb_flags -Werror)
    endif()
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/tb/injector_bitexact_tb.cpp TARGET_DIRECTORY ${tb}
                                PROPERTIES COMPILE_OPTIONS "${tb_flags}")
    add_test(NAME hw.rtl_bitexact.${name} COMMAND ${tb} 10000000)
  else()
    add_test(NAME hw.rtl_bitexact.${name}
             COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: verilator not found (scripts/install-deps installs it)")
  endif()
  set_tests_properties(hw.rtl_bitexact.${name} PROPERTIES LABELS hw TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIPPED:")
endforeach()

if(FOGLAB_VERILATOR)
  add_test(NAME hw.rtl_lint
           COMMAND ${CMAKE_COMMAND} -DVERILATOR=${FOGLAB_VERILATOR} "-DSOURCES=${FOGLAB_RTL_SOURCES}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/rtl_lint.cmake)
else()
  add_test(NAME hw.rtl_lint
           COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: verilator not found (scripts/install-deps installs it)")
endif()
set_tests_properties(hw.rtl_lint PROPERTIES LABELS hw TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIPPED:")

find_program(FOGLAB_YOSYS yosys)
if(FOGLAB_YOSYS)
  add_test(NAME hw.rtl_synth
           COMMAND ${CMAKE_COMMAND} -DYOSYS=${FOGLAB_YOSYS} "-DSOURCES=${FOGLAB_RTL_SOURCES}" -DDAC_BITS=16
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/rtl_synth.cmake)
else()
  add_test(NAME hw.rtl_synth
           COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: yosys not found (scripts/install-deps installs it)")
endif()
set_tests_properties(hw.rtl_synth PROPERTIES LABELS hw TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIPPED:")

# The firmware built as a gyro's processor builds it: C11, -ffreestanding -nostdinc with only the compiler's own
# freestanding headers (so nothing beyond <stdint.h>/<stddef.h> resolves), -mgeneral-regs-only (any floating point
# fails to compile), warnings as errors, and no undefined symbol in the object (no libc, no memcpy/memset calls).
add_test(NAME hw.firmware_freestanding
         COMMAND ${CMAKE_COMMAND} -DCC=${CMAKE_C_COMPILER} -DNM=${CMAKE_NM}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/firmware/fog_selftest.c -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/firmware_freestanding.cmake)
set_tests_properties(hw.firmware_freestanding PROPERTIES LABELS hw TIMEOUT 60)
# Its tests on the host under AddressSanitizer and UndefinedBehaviorSanitizer (whatever the build's own flags).
set(fw_sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_executable(foglab_firmware_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests/fog_selftest_test.cpp
                                     ${CMAKE_CURRENT_SOURCE_DIR}/firmware/fog_selftest.c)
target_include_directories(foglab_firmware_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/firmware)
target_link_libraries(foglab_firmware_tests PRIVATE GTest::gtest GTest::gtest_main)
set_target_properties(foglab_firmware_tests PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
foglab_target_options(foglab_firmware_tests)
target_compile_options(foglab_firmware_tests PRIVATE ${fw_sanitize})
target_link_options(foglab_firmware_tests PRIVATE -fsanitize=address,undefined)
gtest_discover_tests(foglab_firmware_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX hw.firmware.
                     PROPERTIES LABELS hw TIMEOUT 120 ENVIRONMENT "UBSAN_OPTIONS=halt_on_error=1")

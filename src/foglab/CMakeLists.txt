# One library per layer (STYLE.md point 7); the CLI on top.
foglab_add_layer(core SOURCES core/error.cpp core/safe_text.cpp core/input_file.cpp core/quantity.cpp core/did_you_mean.cpp
                 DEPS Boost::headers)
foglab_add_layer(config SOURCES config/load_config.cpp config/config_toml.cpp config/config_template.cpp config/crosstalk_table_csv.cpp config/derived.cpp config/board_config.cpp
                 DEPS foglab::core tomlplusplus::tomlplusplus fmt::fmt)
foglab_add_layer(plant SOURCES plant/crosstalk.cpp plant/crosstalk_code_table.cpp plant/detector_noise.cpp
                 plant/circuit_equivalent.cpp
                 DEPS foglab::config)
foglab_add_layer(stimulus SOURCES stimulus/rate_profile.cpp DEPS foglab::core)
foglab_add_layer(loop SOURCES loop/phase_engine.cpp loop/lock_theory.cpp loop/sample_engine.cpp
                 loop/characterize.cpp loop/drive_block.cpp loop/board_engine.cpp
                 DEPS foglab::plant foglab::stimulus fmt::fmt)
foglab_add_layer(io SOURCES io/atomic_file.cpp io/trace_writer.cpp
                 io/line_source.cpp io/log_reader.cpp io/delimited_log_reader.cpp io/json_lines_log_reader.cpp
                 io/npy_log_reader.cpp io/array_log_reader.cpp io/timestamp_check.cpp io/progress.cpp io/json_check.cpp
                 DEPS foglab::core fmt::fmt nlohmann_json::nlohmann_json)
foglab_add_layer(analysis SOURCES analysis/allan_deviation.cpp analysis/allan_analysis.cpp analysis/noise_terms.cpp analysis/block_average.cpp
                 analysis/integrated_angle.cpp analysis/envelope_decimator.cpp
                 DEPS foglab::core Boost::headers Eigen3::Eigen fmt::fmt)
foglab_add_layer(procedures SOURCES procedures/swept_loop_model.cpp procedures/ramp_density.cpp procedures/swept_fit.cpp procedures/fit_starts.cpp
                 procedures/ramp_regression.cpp
                 procedures/zero_output.cpp procedures/deadband_procedure.cpp procedures/adaptive_edge_search.cpp
                 procedures/board_procedure.cpp procedures/suppression_evaluation.cpp procedures/log_analysis.cpp
                 procedures/log_record.cpp procedures/log_gyro.cpp procedures/scale_factor_fit.cpp procedures/log_columns.cpp
                 procedures/constant_rate_run.cpp procedures/injector_sequence.cpp procedures/suppression_comparison.cpp
                 procedures/board_run.cpp procedures/gyro_info.cpp procedures/rate_log.cpp procedures/allan_log.cpp
                 procedures/run_time_estimate.cpp procedures/rate_arguments.cpp procedures/deadband_arguments.cpp
                 procedures/deadband_plan.cpp procedures/firmware_selftest.cpp ${PROJECT_SOURCE_DIR}/hw/firmware/fog_selftest.c
                 procedures/command_arguments.cpp procedures/inject_formats.cpp procedures/drive_injector_warning.cpp
                 procedures/crosstalk_sign.cpp procedures/exit_lag.cpp
                 DEPS foglab::loop foglab::io foglab::analysis Eigen3::Eigen)
# The self-test firmware (hw/firmware, C11) runs in the loop of procedures/firmware_selftest.cpp as it is.
target_include_directories(foglab_procedures PRIVATE ${PROJECT_SOURCE_DIR}/hw/firmware)
set_target_properties(foglab_procedures PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
# The layers above are the library, which needs no node_modules. FOGLAB_BUILD_REPORT=OFF stops here: no report layer,
# no CLI.
if(NOT FOGLAB_BUILD_REPORT)
  return()
endif()
# report: the HTML reports. uPlot's JS and CSS (node_modules, installed by `make deps` with npm ci) and the page's own
# renderer are embedded into a generated .cpp, so the binary needs no file at run time.
set(FOGLAB_UPLOT_DIST ${PROJECT_SOURCE_DIR}/node_modules/uplot/dist)
foreach(asset uPlot.iife.min.js uPlot.min.css)
  if(NOT EXISTS ${FOGLAB_UPLOT_DIST}/${asset})
    message(FATAL_ERROR "foglab: ${FOGLAB_UPLOT_DIST}/${asset} is missing; the HTML reports embed it. "
                        "Run `make deps` (scripts/install-deps runs npm ci from package-lock.json).")
  endif()
endforeach()
set(report_inputs ${FOGLAB_UPLOT_DIST}/uPlot.iife.min.js ${FOGLAB_UPLOT_DIST}/uPlot.min.css
    ${CMAKE_CURRENT_SOURCE_DIR}/report/report_page.js ${CMAKE_CURRENT_SOURCE_DIR}/report/report_page.css)
string(REPLACE ";" "|" report_inputs_arg "${report_inputs}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
                   COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
                           -DINPUTS=${report_inputs_arg} "-DNAMES=uplot_js|uplot_css|page_js|page_css"
                           -P ${PROJECT_SOURCE_DIR}/cmake/FoglabEmbed.cmake
                   DEPENDS ${report_inputs} ${PROJECT_SOURCE_DIR}/cmake/FoglabEmbed.cmake
                   COMMENT "Embedding the report assets (uPlot, report_page.js/.css)" VERBATIM)
foglab_add_layer(report SOURCES report/report_page.cpp report/sweep_charts.cpp report/adaptive_search_charts.cpp
                 report/simulate_charts.cpp report/analysis_charts.cpp report/command_reports.cpp report/report_summary.cpp report/result_tables.cpp ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
                 DEPS foglab::procedures foglab::analysis foglab::io nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(foglab_report PRIVATE FOGLAB_VERSION="${PROJECT_VERSION}")
foglab_add_layer(cli_lib SOURCES cli/common.cpp cli/help_text.cpp cli/info_command.cpp cli/init_command.cpp cli/completion_command.cpp cli/simulate_command.cpp cli/characterize_command.cpp cli/inject_command.cpp cli/deadband_command.cpp
                 cli/log_options.cpp cli/allan_command.cpp cli/analyze_command.cpp cli/board_command.cpp
                 cli/suppression_command.cpp cli/plan_command.cpp cli/report_options.cpp cli/parse_entry.cpp
                 cli/option_checks.cpp
                 DEPS foglab::loop foglab::io foglab::analysis foglab::procedures foglab::report CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
# cli_lib is the CLI's option parsing and printing, for the foglab executable and its tests: not installed or exported
# (docs/library.md). A program that uses foglab calls the layers.
foglab_keep_internal(cli_lib)

add_executable(foglab cli/main.cpp)
target_link_libraries(foglab PRIVATE foglab::cli_lib)
target_compile_definitions(foglab PRIVATE FOGLAB_VERSION="${PROJECT_VERSION}")
foglab_target_options(foglab)
set_target_properties(foglab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The bash completion script (from the CLI's option tree: `foglab completion bash`) and the man page (help2man, from
# `foglab --help` and `foglab help COMMAND`), written after each link of foglab and installed by `cmake --install`.
include(GNUInstallDirs)
set(FOGLAB_COMPLETION ${PROJECT_BINARY_DIR}/share/foglab.bash)
set(FOGLAB_MAN_PAGE ${PROJECT_BINARY_DIR}/share/foglab.1)
find_program(HELP2MAN help2man)
set(foglab_share_commands COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/share
    COMMAND sh -c "$<TARGET_FILE:foglab> completion bash > ${FOGLAB_COMPLETION}")
if(HELP2MAN)
  list(APPEND foglab_share_commands COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
       --name "a laboratory for digital closed-loop fiber-optic gyroscopes"
       --include ${PROJECT_SOURCE_DIR}/docs/foglab.h2m --output ${FOGLAB_MAN_PAGE} $<TARGET_FILE:foglab>)
else()
  message(STATUS "foglab: help2man not found (scripts/install-deps installs it): no man page")
endif()
add_custom_command(TARGET foglab POST_BUILD ${foglab_share_commands} VERBATIM)
install(FILES ${FOGLAB_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME foglab)
if(HELP2MAN)
  install(FILES ${FOGLAB_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

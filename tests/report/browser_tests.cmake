# Browser tests of the HTML reports (ctest label `browser`): report_browser.mjs runs foglab with --json --report,
# opens the page in Debian's chromium, headless, through playwright-core (both installed by scripts/install-deps),
# and checks that it loads with no console error and no network request, that every chart is drawn and that the
# numbers on the page are the --json numbers of the same run. One test per kind of report: each command, the adaptive
# search and the turntable, a headerless log for allan, analyze with and without its gyro.
find_program(FOGLAB_NODE node REQUIRED)
set(FOGLAB_CHROMIUM /usr/bin/chromium CACHE FILEPATH "chromium the browser tests drive")
foreach(case deadband deadband-adaptive deadband-turntable simulate characterize allan allan-headerless analyze analyze-log)
  add_test(NAME report_browser.${case}
           COMMAND ${FOGLAB_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report/report_browser.mjs ${case} $<TARGET_FILE:foglab>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_browser)
  set_tests_properties(report_browser.${case} PROPERTIES LABELS browser TIMEOUT 120
                       ENVIRONMENT "FOGLAB_CHROMIUM=${FOGLAB_CHROMIUM}")
endforeach()

# `wbp serve` and its clients end to end, each test on an LCM bus of its own (run_isolated.sh:
# `unshare -r -n` with a multicast route on lo; skipped with a message where that fails).
if(NOT WBP_WITH_LCM)
  return()
endif()
wbp_add_test(test_lcm_messages SOURCES test_lcm_messages.cc
  LIBS wbp_messaging wbp_synthetic_plans)
target_include_directories(test_lcm_messages PRIVATE ${PROJECT_SOURCE_DIR})

# One executable, registered test by test below (not through wbp_add_test).
add_executable(test_lcm_serve test_lcm_serve.cc)
target_link_libraries(test_lcm_serve PRIVATE wbp_planning wbp_lcmtypes wbp_options GTest::gtest_main)
target_compile_definitions(test_lcm_serve PRIVATE WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WBP_EXE="$<TARGET_FILE:wbp>")
target_include_directories(test_lcm_serve PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_lcm_serve wbp)
foreach(name SolvesAnIkAndATrajectoryRequest AnswersBadMessagesAndCarriesOn
    ACancelStopsALongSolve ADeadlineTimesOut AFullQueueAnswersBusy SigtermAnswersEverything
    AVanishedClientDoesNotStopTheServer AFloodIsAnsweredRequestByRequest
    ALoggedSessionReplaysIntoListen TheAnswerCarriesThePlannersWarnings ReplansFromAKeptPlan)
  add_test(NAME lcm_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_isolated.sh $<TARGET_FILE:test_lcm_serve>
      --gtest_filter=LcmServe.${name})
  set_tests_properties(lcm_${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS lcm)
endforeach()

# The Python example client (skipped with a message unless `import lcm` works).
add_test(NAME lcm_python_client
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_isolated.sh
    ${CMAKE_CURRENT_SOURCE_DIR}/run_python_client.sh $<TARGET_FILE:wbp> ${PROJECT_SOURCE_DIR}
    ${WBP_LCMTYPES_PYTHON_DIR})
set_tests_properties(lcm_python_client PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS lcm)

# `wbp publish` into `wbp listen`.
add_test(NAME lcm_publish_listen
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_isolated.sh
    ${CMAKE_CURRENT_SOURCE_DIR}/run_publish_listen.sh $<TARGET_FILE:wbp> ${PROJECT_SOURCE_DIR})
set_tests_properties(lcm_publish_listen PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS lcm)

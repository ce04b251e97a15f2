# The `wbp` command. One source file per subcommand (<name>_command.cc), registered in main.cc.
add_executable(wbp
  main.cc
  model_arguments.cc
  model_info_command.cc
  kinematics_command.cc
  ik_command.cc
  check_command.cc
  export_command.cc
  plan_command.cc
  view_command.cc)
target_link_libraries(wbp PRIVATE wbp_core wbp_planning wbp_viewer wbp_options CLI11::CLI11 nlohmann_json::nlohmann_json)
if(WBP_WITH_LCM)
  target_sources(wbp PRIVATE serve_command.cc request_command.cc publish_command.cc
    listen_command.cc)
  target_link_libraries(wbp PRIVATE wbp_messaging)
  target_compile_definitions(wbp PRIVATE WBP_WITH_LCM)
endif()
install(TARGETS wbp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

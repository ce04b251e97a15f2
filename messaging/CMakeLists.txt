# wbp::messaging: the planner on the LCM bus (docs/lcm.md): message conversions, the checked
# decoder, PlanPublisher and the server of `wbp serve`.
add_library(wbp_messaging)
add_library(wbp::messaging ALIAS wbp_messaging)
set_target_properties(wbp_messaging PROPERTIES EXPORT_NAME messaging OUTPUT_NAME wbp_messaging)
target_include_directories(wbp_messaging PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${WBP_INCLUDE_INSTALL_DIR}>)
target_link_libraries(wbp_messaging
  PUBLIC wbp_planning wbp_lcmtypes
  PRIVATE $<BUILD_INTERFACE:wbp_options> nlohmann_json::nlohmann_json)
target_compile_definitions(wbp_messaging PRIVATE WBP_VERSION="${PROJECT_VERSION}")
target_sources(wbp_messaging PRIVATE check_request.cc plan_messages.cc plan_publisher.cc plan_server.cc
  receiving_url.cc)
install(TARGETS wbp_messaging EXPORT wbpTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES channels.h check_request.h decode_message.h plan_messages.h plan_publisher.h plan_server.h
  receiving_url.h
  DESTINATION ${WBP_INCLUDE_INSTALL_DIR}/messaging)

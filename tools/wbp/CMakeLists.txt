add_executable(wbp main.cc)
target_link_libraries(wbp PRIVATE wbp_core wbp_options CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS wbp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

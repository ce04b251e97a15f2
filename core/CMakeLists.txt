# wbp::core — robot model, kinematics, the NLP interface and plans. Each subfolder adds its
# sources to the one library.
add_library(wbp_core)
add_library(wbp::core ALIAS wbp_core)
set_target_properties(wbp_core PROPERTIES EXPORT_NAME core OUTPUT_NAME wbp_core)
target_include_directories(wbp_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${WBP_INCLUDE_INSTALL_DIR}>)
target_link_libraries(wbp_core
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:wbp_options> urdfdom::urdfdom_model tinyxml2::tinyxml2 yaml-cpp
          nlohmann_json::nlohmann_json)
if(WBP_CHECK_NO_MALLOC)
  target_compile_definitions(wbp_core
    PUBLIC $<BUILD_INTERFACE:EIGEN_RUNTIME_NO_MALLOC> $<BUILD_INTERFACE:WBP_CHECK_NO_MALLOC>)
endif()

add_subdirectory(model)
add_subdirectory(kinematics)
add_subdirectory(nlp)
add_subdirectory(util)
add_subdirectory(geometry)

install(TARGETS wbp_core EXPORT wbpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${WBP_INCLUDE_INSTALL_DIR}/core
  FILES_MATCHING PATTERN "*.h")

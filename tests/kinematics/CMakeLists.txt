# Kinematics tests: one executable per unit, sharing the programmatic test models.
add_library(wbp_kinematics_test_models STATIC test_models.cc)
target_link_libraries(wbp_kinematics_test_models PUBLIC wbp::core PRIVATE wbp_options)

foreach(unit forward_kinematics frame_jacobian center_of_mass centroidal_momentum second_order
    configuration)
  wbp_add_test(kinematics_${unit}_test SOURCES ${unit}_test.cc
    LIBS wbp_kinematics_test_models wbp::core)
endforeach()

# The allocation fence: Eigen checks EIGEN_RUNTIME_NO_MALLOC with eigen_assert, which NDEBUG
# (Release) compiles out. So this test builds the kinematics and model sources again, with
# NDEBUG undefined in every translation unit it links, and does not use the Release library.
set(kinematics_sources kinematics_data.cc kinematics.cc configuration.cc second_order.cc)
list(TRANSFORM kinematics_sources PREPEND ${PROJECT_SOURCE_DIR}/core/kinematics/)
add_library(wbp_kinematics_checked STATIC ${kinematics_sources}
  ${PROJECT_SOURCE_DIR}/core/model/model.cc test_models.cc)
target_include_directories(wbp_kinematics_checked PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wbp_kinematics_checked PUBLIC Eigen3::Eigen PRIVATE wbp_options)
target_compile_options(wbp_kinematics_checked PUBLIC -UNDEBUG)
if(WBP_CHECK_NO_MALLOC)
  target_compile_definitions(wbp_kinematics_checked PUBLIC EIGEN_RUNTIME_NO_MALLOC
    WBP_CHECK_NO_MALLOC)
endif()
wbp_add_test(kinematics_no_malloc_test SOURCES no_malloc_test.cc LIBS wbp_kinematics_checked)

# Pinocchio reference values on the shared robot models (skips if ../shared is absent).
wbp_add_test(kinematics_reference_test SOURCES reference_test.cc
  LIBS wbp_kinematics_test_models wbp::core nlohmann_json::nlohmann_json)

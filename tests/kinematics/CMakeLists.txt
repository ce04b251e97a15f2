# Kinematics tests: one executable per unit, sharing the programmatic test models.
add_library(wbp_kinematics_test_models STATIC test_models.cc)
target_link_libraries(wbp_kinematics_test_models PUBLIC wbp::core PRIVATE wbp_options)

foreach(unit forward_kinematics frame_placement frame_jacobian center_of_mass centroidal_momentum
    second_order configuration mimic mirror_symmetry)
  wbp_add_test(kinematics_${unit}_test SOURCES ${unit}_test.cc
    LIBS wbp_kinematics_test_models wbp::core)
endforeach()

# The allocation fence: Eigen checks EIGEN_RUNTIME_NO_MALLOC with eigen_assert, which NDEBUG
# (Release) compiles out. So under WBP_CHECK_NO_MALLOC this test builds the kinematics
# sources again with NDEBUG undefined, instead of using the Release library's copies. Without
# the option the test only runs the calls.
if(WBP_CHECK_NO_MALLOC)
  set(kinematics_sources kinematics_data.cc kinematics.cc configuration.cc second_order.cc)
  list(TRANSFORM kinematics_sources PREPEND ${PROJECT_SOURCE_DIR}/core/kinematics/)
  # Linked before wbp::core (which still provides the model), so the executable's references to
  # the kinematics functions resolve to these checked copies.
  add_library(wbp_kinematics_checked STATIC ${kinematics_sources} test_models.cc)
  target_include_directories(wbp_kinematics_checked PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(wbp_kinematics_checked PUBLIC Eigen3::Eigen wbp::core PRIVATE wbp_options)
  target_compile_options(wbp_kinematics_checked PUBLIC -UNDEBUG)
  target_compile_definitions(wbp_kinematics_checked PUBLIC EIGEN_RUNTIME_NO_MALLOC
    WBP_CHECK_NO_MALLOC)
  wbp_add_test(kinematics_no_malloc_test SOURCES no_malloc_test.cc LIBS wbp_kinematics_checked)
else()
  wbp_add_test(kinematics_no_malloc_test SOURCES no_malloc_test.cc
    LIBS wbp_kinematics_test_models wbp::core)
endif()

# Pinocchio reference values on the shared robot models (skips if ../shared is absent).
wbp_add_test(kinematics_reference_test SOURCES reference_test.cc
  LIBS wbp_kinematics_test_models wbp::core nlohmann_json::nlohmann_json)

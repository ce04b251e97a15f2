cmake_minimum_required(VERSION 3.22)
project(wbp VERSION 0.1.0 LANGUAGES CXX)

# ---- Options ------------------------------------------------------------------------------------
option(WBP_WITH_NLOPT "Build the NLopt SLSQP solver backend" ON)
option(WBP_WITH_CERES "Build the Ceres feasibility solver backend" ON)
option(WBP_WITH_IPOPT "Build the IPOPT solver backend" ON)
option(WBP_BUILD_TESTS "Build the test suite" ON)
option(WBP_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(WBP_WITH_LCM "Build the LCM types, `wbp serve` and its clients (docs/lcm.md)" ON)
option(WBP_CHECK_NO_MALLOC
       "Define EIGEN_RUNTIME_NO_MALLOC so tests can prove hot paths do not allocate" OFF)
option(WBP_WERROR "Treat warnings in wbp's own code as errors" ON)
option(BUILD_SHARED_LIBS "Build wbp's libraries as shared libraries (needed for plugins)" ON)
set(WBP_SANITIZE "" CACHE STRING
    "Sanitizers for every target, as for -fsanitize= (e.g. address,undefined); empty: none")
option(WBP_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
# Tests and the `wbp` tool's command files are glue around the libraries, which keep the build
# type's optimisation: at -Og they compile in a third less time (docs/reliability.md "Sanitizers").
set(WBP_GLUE_OPTIMIZATION "-Og" CACHE STRING
    "Optimisation flag for tests/ and tools/ (empty: the build type's, e.g. -O3 in Release)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
if(NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
include(CMakePackageConfigHelpers)
find_package(PkgConfig REQUIRED)

# ---- Dependencies (Debian 12 packages only; scripts/setup.sh installs them) -----------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED CONFIG)
find_package(tinyxml2 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fcl 0.7 REQUIRED CONFIG)
find_package(assimp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
if(WBP_WITH_NLOPT)
  find_package(NLopt 2.7 REQUIRED CONFIG)
endif()
if(WBP_WITH_CERES)
  # Debian's Ceres target names ATLAS' libf77blas.so and libatlas.so besides libblas.so and
  # liblapack.so, and its SuiteSparse lookup (CMake's FindBLAS) prefers them too. Linked
  # directly, they supply dgemm_ to everything loaded after them, MUMPS (IPOPT's linear solver)
  # included, whatever BLAS Debian's alternatives select. Without them BLAS and LAPACK come
  # from libblas.so.3 and liblapack.so.3, i.e. the best installed implementation (ATLAS by
  # default; OpenBLAS with WBP_OPENBLAS=1 scripts/setup.sh: docs/solvers.md "BLAS").
  if(NOT DEFINED BLA_VENDOR)
    set(BLA_VENDOR Generic)
  endif()
  find_package(Ceres 2.1 REQUIRED CONFIG)
  get_target_property(wbp_ceres_libraries Ceres::ceres INTERFACE_LINK_LIBRARIES)
  list(FILTER wbp_ceres_libraries EXCLUDE REGEX "/lib(f77blas|atlas)\\.so$")
  set_target_properties(Ceres::ceres PROPERTIES INTERFACE_LINK_LIBRARIES "${wbp_ceres_libraries}")
endif()
if(WBP_WITH_IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
if(WBP_WITH_LCM)
  pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
endif()

# ---- Sanitizers (docs/reliability.md): every target, tests and plugins included ------------------
if(WBP_SANITIZE)
  # No recovery: the first report fails the test. Frame pointers for readable stacks.
  set(WBP_SANITIZE_FLAGS -fsanitize=${WBP_SANITIZE} -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${WBP_SANITIZE_FLAGS})
  add_link_options(${WBP_SANITIZE_FLAGS})
  add_compile_definitions(WBP_SANITIZED)
  # For the tests that build a project against the installed wbp (tests/install,
  # examples/out_of_tree): they need the same runtime.
  string(REPLACE ";" " " WBP_SANITIZE_FLAGS_STRING "${WBP_SANITIZE_FLAGS}")
  message(STATUS "wbp: sanitizers on: ${WBP_SANITIZE_FLAGS_STRING}")
endif()
if(WBP_FUZZ)
  # Coverage instrumentation for libFuzzer in every target; the fuzz executables link the
  # fuzzer runtime (tests/fuzz). Use with WBP_SANITIZE=address,undefined.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ---- Compile flags for wbp's own code -----------------------------------------------------------
add_library(wbp_options INTERFACE)
add_library(wbp::options ALIAS wbp_options)
target_compile_options(wbp_options INTERFACE
  $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wno-unused-parameter>
  $<BUILD_INTERFACE:$<$<BOOL:${WBP_WERROR}>:-Werror>>)
if(WBP_CHECK_NO_MALLOC)
  # Only installs Eigen's allocation check; allocation stays allowed unless a test fences a call.
  target_compile_definitions(wbp_options INTERFACE EIGEN_RUNTIME_NO_MALLOC WBP_CHECK_NO_MALLOC)
endif()
install(TARGETS wbp_options EXPORT wbpTargets)

set(WBP_INCLUDE_INSTALL_DIR ${CMAKE_INSTALL_INCLUDEDIR}/wbp)

# ---- Libraries and tools ------------------------------------------------------------------------
add_subdirectory(core)
add_subdirectory(constraints)
add_subdirectory(solvers)
add_subdirectory(planning)
add_subdirectory(viewer)
if(WBP_WITH_LCM)
  add_subdirectory(lcmtypes)
  add_subdirectory(messaging)
endif()
add_subdirectory(tools)

if(WBP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(examples/plugin)
endif()
if(WBP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(WBP_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(bench)
endif()

# ---- Package config: find_package(wbp) -> wbp::core, wbp::constraints, wbp::solvers -------------
install(EXPORT wbpTargets NAMESPACE wbp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wbp)
configure_package_config_file(cmake/wbpConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/wbpConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wbp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wbpConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
# The bundled robot models (URDF + frames YAML + nominal state), in <prefix>/share/wbp/models.
install(DIRECTORY models/quadruped models/humanoid
  DESTINATION ${CMAKE_INSTALL_DATADIR}/wbp/models)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wbpConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/wbpConfigVersion.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wbp)

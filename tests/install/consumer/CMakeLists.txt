# A minimal project that uses an installed wbp exactly as a user would: find_package(wbp) and
# link wbp::core. Built and run by tests/install/run_install_test.cmake.
cmake_minimum_required(VERSION 3.22)
project(wbp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(wbp REQUIRED)
message(STATUS "wbp_consumer: using wbp ${wbp_VERSION} from ${wbp_DIR}")

add_library(wbp_consumer_main OBJECT main.cc)
target_link_libraries(wbp_consumer_main PRIVATE wbp::core)

add_executable(wbp_consumer $<TARGET_OBJECTS:wbp_consumer_main>)
target_link_libraries(wbp_consumer PRIVATE wbp::core)

# The same program linked against every exported library: proves that each installed library
# and its exported dependencies link (no missing symbol, no missing imported target).
set(all_libraries wbp::core)
foreach(library wbp::constraints wbp::solvers wbp::planning)
  if(TARGET ${library})
    list(APPEND all_libraries ${library})
  endif()
endforeach()
message(STATUS "wbp_consumer: exported libraries ${all_libraries}")
add_executable(wbp_consumer_all $<TARGET_OBJECTS:wbp_consumer_main>)
target_link_libraries(wbp_consumer_all PRIVATE ${all_libraries})

# A minimal project that uses an installed wbp exactly as a user would: find_package(wbp) and
# link wbp::core. Built and run by tests/install/run_install_test.cmake.
cmake_minimum_required(VERSION 3.22)
project(wbp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(wbp REQUIRED)
message(STATUS "wbp_consumer: using wbp ${wbp_VERSION} from ${wbp_DIR}")

add_executable(wbp_consumer main.cc)
target_link_libraries(wbp_consumer PRIVATE wbp::core)

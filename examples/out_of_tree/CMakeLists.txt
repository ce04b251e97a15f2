# An out-of-tree project on an installed wbp: a custom constraint in C++ (a PostureConstraint
# subclass) added to a Problem and solved with SLSQP.
#   cmake -S examples/out_of_tree -B build-oot -DCMAKE_PREFIX_PATH=<wbp install prefix>
#   cmake --build build-oot && build-oot/hand_above_head <prefix>/share/wbp/models/humanoid/humanoid.urdf
cmake_minimum_required(VERSION 3.22)
project(wbp_out_of_tree_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(wbp 0.1 REQUIRED)

add_executable(hand_above_head hand_above_head.cc)
target_link_libraries(hand_above_head PRIVATE wbp::constraints wbp::solvers)

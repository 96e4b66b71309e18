# A downstream project that uses an installed dcol through find_package.
cmake_minimum_required(VERSION 3.20)
project(dcol_downstream LANGUAGES CXX)
find_package(dcol 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE dcol::dcol)

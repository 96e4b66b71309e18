cmake_minimum_required(VERSION 3.20)
project(dcol VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DCOL_BUILD_TESTS "Build the test suite" ON)
option(DCOL_BUILD_BENCH "Build the benchmarks" ON)
option(DCOL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

add_library(dcol_warnings INTERFACE)
target_compile_options(dcol_warnings INTERFACE -Wall -Wextra -Wpedantic)
# No fused multiply-adds: the AVX2 and AVX-512 variants of hot loops (core/vector_clones.hpp)
# then compute what the baseline code does, so results do not depend on the CPU's ISA.
add_library(dcol_floating_point INTERFACE)
target_compile_options(dcol_floating_point INTERFACE -ffp-contract=off)
target_link_libraries(dcol_warnings INTERFACE dcol_floating_point)
if(DCOL_SANITIZE)
  target_compile_options(dcol_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(dcol_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(yaml-cpp REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(SuiteSparseLibs REQUIRED)

add_subdirectory(src)
add_subdirectory(apps)

if(DCOL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(DCOL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Installation and the exported package: find_package(dcol) gives dcol::dcol.
install(DIRECTORY include/dcol DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS dcol dcol_pardiso EXPORT dcolTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT dcolTargets NAMESPACE dcol:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dcol)
configure_package_config_file(cmake/dcolConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/dcolConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dcol)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dcolConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dcolConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/dcolConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dcol)

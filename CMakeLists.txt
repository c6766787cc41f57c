# featherfold: aeroelastic analysis of tilt-rotor and folding-proprotor aircraft.
cmake_minimum_required(VERSION 3.25)
project(featherfold VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(CTest)  # provides BUILD_TESTING
option(FEATHERFOLD_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(FEATHERFOLD_WERROR "Treat compiler warnings as errors" OFF)
option(FEATHERFOLD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FEATHERFOLD_FPE_TRAP "Trap floating-point exceptions (invalid, divide-by-zero, overflow) in the CLI and tests" OFF)
option(FEATHERFOLD_EIGEN_NAN_INIT "Initialise Eigen matrices with NaN (debugging)" OFF)
# LAPACK (LAPACKE over OpenBLAS) for the larger eigenproblems of the k-method, p-k and gust (core/eigen_solvers).
option(FEATHERFOLD_LAPACK "Use LAPACKE with OpenBLAS for the larger dense eigenproblems" ON)
# Off by default: the binaries and the installed library then run on any x86-64 machine and give the same round-off
# everywhere (CI, the example baselines). On for a build that only runs where it was compiled.
# Unity build: the library's, CLI's and benchmarks' sources compiled in batches of 12, so the Eigen, json and fmt
# code that the files of a batch share is instantiated and optimised once per batch (about 30 % less compile time of
# the library, measured in CPU seconds). Off: every file compiled alone.
option(FEATHERFOLD_UNITY_BUILD "Compile the library, CLI and benchmarks in unity batches" ON)
option(FEATHERFOLD_NATIVE "Compile for this machine's vector instructions (-march=native)" OFF)
# libFuzzer targets of the input readers (fuzz/; clang only, a build folder of its own: scripts/fuzz.sh). Off: the
# same targets build as replay executables of the kept regression inputs (tests).
option(FEATHERFOLD_FUZZ "Build the fuzz targets with clang's libFuzzer, AddressSanitizer and UBSan" OFF)
# Off: UBSan only (no AddressSanitizer, no leak check), for throughput: AddressSanitizer's allocator is most of a
# case-file run; its corpus is then replayed by the AddressSanitizer build (scripts/fuzz.sh, docs/VALIDATION.md).
option(FEATHERFOLD_FUZZ_ASAN "With FEATHERFOLD_FUZZ: AddressSanitizer in the fuzz targets" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense)
find_package(Threads REQUIRED)
# MPI for `mpirun -n N featherfold study` (Open MPI from Debian). On by default where found: the same binary then
# serves one machine and a cluster, and it costs nothing otherwise (MPI is initialised only in a study started
# by mpirun; the library and the Python package never link it). Off, or not found: studies run on threads only.
set(MPI_CXX_SKIP_MPICXX ON)  # MPI's C functions only (no deprecated C++ bindings)
find_package(MPI COMPONENTS CXX QUIET)
option(FEATHERFOLD_MPI "Build the study command's MPI cluster (mpirun -n N featherfold study)" ${MPI_CXX_FOUND})
if(FEATHERFOLD_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "FEATHERFOLD_MPI=ON but no MPI found (Debian: libopenmpi-dev openmpi-bin)")
endif()
if(FEATHERFOLD_LAPACK)
  find_path(LAPACKE_INCLUDE_DIR lapacke.h REQUIRED)  # Debian: /usr/include, on the default path
  find_library(LAPACKE_LIBRARY lapacke REQUIRED)
  find_library(OPENBLAS_LIBRARY openblas REQUIRED)  # listed first: its LAPACK and BLAS serve LAPACKE
endif()
if(FEATHERFOLD_NATIVE)
  add_compile_options(-march=native)
endif()

add_library(featherfold_warnings INTERFACE)
target_compile_options(featherfold_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)  # GCC 12 false positives in <string> (GCC bug 105329)
if(FEATHERFOLD_WERROR)
  target_compile_options(featherfold_warnings INTERFACE -Werror)
endif()
if(FEATHERFOLD_SANITIZE)
  # UndefinedBehaviorSanitizer without its pointer checks (alignment, null, vptr, object-size, pointer-overflow):
  # they double the compile time of the Eigen-heavy files (measured: 26.6 s against 12.0 s CPU for k_method.cpp at
  # -O1) and AddressSanitizer reports the invalid accesses they would find. The rest (integer overflow, shifts,
  # division by zero, bool and enum loads, bounds, unreachable, missing return) stays.
  set(FEATHERFOLD_SANITIZERS -fsanitize=address,undefined -fno-sanitize=alignment,null,vptr,object-size,pointer-overflow)
  add_compile_options(${FEATHERFOLD_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(${FEATHERFOLD_SANITIZERS})
endif()

if(FEATHERFOLD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FEATHERFOLD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # every file with coverage instrumentation for libFuzzer; the sanitizer checks as in FEATHERFOLD_SANITIZE
  set(FEATHERFOLD_FUZZ_SANITIZERS undefined)
  if(FEATHERFOLD_FUZZ_ASAN)
    set(FEATHERFOLD_FUZZ_SANITIZERS address,undefined)
  endif()
  set(FEATHERFOLD_FUZZ_FLAGS -fsanitize=fuzzer-no-link,${FEATHERFOLD_FUZZ_SANITIZERS}
      -fno-sanitize=alignment,null,vptr,object-size,pointer-overflow -fno-sanitize-recover=all)
  add_compile_options(${FEATHERFOLD_FUZZ_FLAGS} -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=${FEATHERFOLD_FUZZ_SANITIZERS})
endif()

# The library: every source below src/, grouped by physical subsystem and analysis.
file(GLOB_RECURSE FEATHERFOLD_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(featherfold ${FEATHERFOLD_SOURCES})
add_library(featherfold::featherfold ALIAS featherfold)
set_target_properties(featherfold PROPERTIES UNITY_BUILD ${FEATHERFOLD_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 12)
# In-tree users of the public headers (Python bindings): featherfold plus include/.
add_library(featherfold_api INTERFACE)
target_include_directories(featherfold_api INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(featherfold_api INTERFACE featherfold)
add_library(featherfold::api ALIAS featherfold_api)
# The public API is include/featherfold/*.hpp (#include <featherfold/analyses.hpp>); the headers under src/ are
# internal (installed to include/featherfold/internal because the public ones include them; not an API).
target_include_directories(featherfold PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                              $<INSTALL_INTERFACE:include>
                                              $<INSTALL_INTERFACE:include/featherfold/internal>)
target_link_libraries(featherfold PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
                                  PRIVATE featherfold_warnings SUNDIALS::cvode_shared SUNDIALS::arkode_shared
                                          SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
                                          SUNDIALS::sunlinsoldense_shared Threads::Threads)
if(FEATHERFOLD_LAPACK)
  target_link_libraries(featherfold PRIVATE ${OPENBLAS_LIBRARY} ${LAPACKE_LIBRARY})
  # only the dispatch file sees LAPACK (the rest of the library compiles the same either way)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/core/eigen_solvers.cpp PROPERTIES
                              COMPILE_DEFINITIONS FEATHERFOLD_HAVE_LAPACK=1)
endif()
target_compile_definitions(featherfold PUBLIC
  FEATHERFOLD_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  $<$<BOOL:${FEATHERFOLD_FPE_TRAP}>:FEATHERFOLD_FPE_TRAP=1>
  $<$<BOOL:${FEATHERFOLD_EIGEN_NAN_INIT}>:EIGEN_INITIALIZE_MATRICES_BY_NAN>)

# The HTML report inlines Vega, Vega-Lite and vega-embed, installed into web/node_modules by scripts/setup.sh
# (npm ci against web/package-lock.json) and installed beside the data.
set(FEATHERFOLD_REPORT_JS_FILES ${PROJECT_SOURCE_DIR}/web/node_modules/vega/build/vega.min.js
    ${PROJECT_SOURCE_DIR}/web/node_modules/vega-lite/build/vega-lite.min.js
    ${PROJECT_SOURCE_DIR}/web/node_modules/vega-embed/build/vega-embed.min.js)
set(FEATHERFOLD_REPORT_JS_DIR ${PROJECT_BINARY_DIR}/report-js)
foreach(js ${FEATHERFOLD_REPORT_JS_FILES})
  if(EXISTS ${js})
    get_filename_component(js_name ${js} NAME)
    configure_file(${js} ${FEATHERFOLD_REPORT_JS_DIR}/${js_name} COPYONLY)  # re-copied when npm ci changes it
  else()
    message(STATUS "report: ${js} not installed (scripts/setup.sh runs npm ci in web/); `featherfold report` will say so")
  endif()
endforeach()
include(GNUInstallDirs)
set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/io/report/report.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  FEATHERFOLD_REPORT_JS_DIR="${FEATHERFOLD_REPORT_JS_DIR}"
  FEATHERFOLD_REPORT_JS_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/featherfold/report-js")

# The command table (app/commands_*.cpp, app/command_runner.cpp), shared by the command line (app/main.cpp)
# and the Python package (python/).
file(GLOB FEATHERFOLD_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cpp)
list(REMOVE_ITEM FEATHERFOLD_APP_SOURCES ${PROJECT_SOURCE_DIR}/app/main.cpp ${PROJECT_SOURCE_DIR}/app/study_mpi.cpp
            ${PROJECT_SOURCE_DIR}/app/one_blas_thread.cpp)
add_library(featherfold_commands OBJECT ${FEATHERFOLD_APP_SOURCES})
target_link_libraries(featherfold_commands PUBLIC featherfold CLI11::CLI11 PRIVATE featherfold_warnings)
set_target_properties(featherfold_commands PROPERTIES UNITY_BUILD ${FEATHERFOLD_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 12)
# The command table and main.cpp parse options and hand them to the library (no numerics, no Eigen): at -O1 in the
# optimized builds they compile in 0.6-0.7 of the -O3 time (docs/VALIDATION.md, Test command); the analyses are
# the library's, compiled as configured.
set(FEATHERFOLD_APP_OPT $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
target_compile_options(featherfold_commands PRIVATE ${FEATHERFOLD_APP_OPT})
# Every featherfold program (command line, tests, benchmarks) stops OpenBLAS's idle worker threads as it starts
# (app/one_blas_thread.cpp, a static initialiser of the executable; the Python module does it at its first solve).
add_library(featherfold_program INTERFACE)
target_sources(featherfold_program INTERFACE ${PROJECT_SOURCE_DIR}/app/one_blas_thread.cpp)
target_link_libraries(featherfold_program INTERFACE featherfold)
# main.cpp compiled once (CLI11 makes it one of the costlier files), linked by the command line and, in a build with
# MPI, by its twin without MPI (tests/CMakeLists.txt).
add_library(featherfold_cli_main OBJECT ${PROJECT_SOURCE_DIR}/app/main.cpp)
target_link_libraries(featherfold_cli_main PUBLIC featherfold_commands featherfold CLI11::CLI11 PRIVATE featherfold_warnings)
target_compile_options(featherfold_cli_main PRIVATE ${FEATHERFOLD_APP_OPT})
add_executable(featherfold_cli)
set_target_properties(featherfold_cli PROPERTIES OUTPUT_NAME featherfold)
target_link_libraries(featherfold_cli PRIVATE featherfold_cli_main featherfold_commands featherfold CLI11::CLI11 featherfold_warnings
                                      featherfold_program)
if(FEATHERFOLD_MPI)
  # the one file that sees mpi.h; it registers itself with the study command (app/study_cluster.hpp)
  target_sources(featherfold_cli PRIVATE ${PROJECT_SOURCE_DIR}/app/study_mpi.cpp)
  target_link_libraries(featherfold_cli PRIVATE MPI::MPI_CXX)
endif()

# The Python package `featherfold` (option FEATHERFOLD_PYTHON; python/CMakeLists.txt).
add_subdirectory(python)

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(BUILD_TESTING OR FEATHERFOLD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(FEATHERFOLD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Installation and a CMake package, so others can find_package(featherfold).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS featherfold featherfold_warnings EXPORT featherfoldTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS featherfold_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/featherfold DESTINATION include FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY src/ DESTINATION include/featherfold/internal FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/featherfold)
install(DIRECTORY ${FEATHERFOLD_REPORT_JS_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/featherfold/report-js OPTIONAL)
install(EXPORT featherfoldTargets NAMESPACE featherfold:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/featherfold)
configure_package_config_file(cmake/featherfoldConfig.cmake.in ${PROJECT_BINARY_DIR}/featherfoldConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/featherfold)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/featherfoldConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/featherfoldConfig.cmake ${PROJECT_BINARY_DIR}/featherfoldConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/featherfold)

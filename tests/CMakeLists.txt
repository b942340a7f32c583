# One test executable per module (README.md "Design"), each under ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# GoogleTest's header, compiled once for every test executable.
add_library(shearband_test_pch OBJECT pch.cpp)
target_link_libraries(shearband_test_pch PUBLIC GTest::gtest shearband_core)
target_precompile_headers(shearband_test_pch PUBLIC <gtest/gtest.h> <Eigen/Core> <vector> <string>)

# shearband_test(<name> <sources...> LIBS <libs...> [NO_PCH])
# NO_PCH: for tests that do not link shearband_core (their compile flags
# differ from the precompiled header's).
function(shearband_test name)
  cmake_parse_arguments(T "NO_PCH" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  if(NOT T_NO_PCH)
    target_precompile_headers(${name} REUSE_FROM shearband_test_pch)
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SHEARBAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

# Each module's tests are listed in a fragment of their own
# (tests/<module>.cmake); SHEARBAND_TEST_MODULES selects which are built.
set(SHEARBAND_TEST_MODULES "core;clumps;analysis;render;cases" CACHE STRING "modules whose tests are built")
foreach(module IN LISTS SHEARBAND_TEST_MODULES)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
endforeach()
# The fuzz targets' replay (and, in build/fuzz, the fuzzers): in every
# build, whatever the modules (tests/fuzz.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz.cmake)

# Every Debian package the build resolved is installed by tests/deps.sh (a
# package present here by chance is missing on a fresh machine), and the
# check fails, naming the package, when one is left off the list.
add_test(NAME Packages.EveryPackageTheBuildUsesIsInstalledByDepsSh
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/check_packages.sh ${PROJECT_BINARY_DIR})
add_test(NAME Packages.ACheckWithoutEigenNamesIt
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/check_packages.sh ${PROJECT_BINARY_DIR} --without libeigen3-dev)
set_tests_properties(Packages.EveryPackageTheBuildUsesIsInstalledByDepsSh PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(Packages.ACheckWithoutEigenNamesIt PROPERTIES
  PASS_REGULAR_EXPRESSION "from package libeigen3-dev, which is not installed by tests/deps.sh" SKIP_RETURN_CODE 77)

# A build with rendering off drops OSMesa and libpng from the executable
# (read from ldd and from the render-off tree's link line).
if(SHEARBAND_RENDER)
  add_test(NAME Render.OffBuildLinksNeitherOSMesaNorLibpng
           COMMAND sh ${PROJECT_SOURCE_DIR}/tests/check_render_off.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(Render.OffBuildLinksNeitherOSMesaNorLibpng PROPERTIES SKIP_RETURN_CODE 77)
endif()

# A real run killed with SIGTERM and resumed gives the run left alone
# (issue 16; the in-process cuts are tests/test_resume.cpp).
add_test(NAME Resume.ARealRunKilledAndResumedGivesTheSameOutputs
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/test_resume_kill.sh $<TARGET_FILE:shearband> ${PROJECT_SOURCE_DIR})
set_tests_properties(Resume.ARealRunKilledAndResumedGivesTheSameOutputs PROPERTIES SKIP_RETURN_CODE 77)
# `shearband sweep --slurm` against a real single-node Slurm the script
# starts and stops (issue 15); skipped where Slurm and munge are not installed.
add_test(NAME Sweep.SlurmArraysRunAndCollectTheSweep
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/test_sweep_slurm.sh $<TARGET_FILE:shearband> ${PROJECT_SOURCE_DIR})
set_tests_properties(Sweep.SlurmArraysRunAndCollectTheSweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# A failed write (a file-size limit standing for a full disk) stops the
# run with a message and keeps an earlier run's complete results.
add_test(NAME Outputs.AFailedWriteStopsTheRunAndKeepsEarlierResults
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/test_disk_full.sh $<TARGET_FILE:shearband> ${PROJECT_SOURCE_DIR})
# Issue 17: README.md's key tables are `shearband keys --markdown` (the
# script says how to regenerate them); the program installs into a prefix
# and runs the installed quick case from elsewhere.
add_test(NAME Keys.ReadmeKeyTablesAreTheKeysOutput
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/readme_keys.sh $<TARGET_FILE:shearband> ${PROJECT_SOURCE_DIR}/README.md)
add_test(NAME Install.TheInstalledProgramRunsTheInstalledQuickCase
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/test_install.sh $<TARGET_FILE:shearband> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
# Issue 17: one short run of the quick case with VTK files and a field
# state every 1% (tests/vtk_run.sh, a fixture), read back by VTK's own
# readers (python3-vtk9) and made into a movie checked with ffprobe (ffmpeg);
# each skips (77) where its tool is not installed.
add_test(NAME Vtk.QuickRunWithVtkAndAStateEveryPercent
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/vtk_run.sh $<TARGET_FILE:shearband> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/vtk_run)
set_tests_properties(Vtk.QuickRunWithVtkAndAStateEveryPercent PROPERTIES FIXTURES_SETUP vtk_run)
add_test(NAME Vtk.FilesReadBackWithVtksOwnReaders
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/test_vtk.sh $<TARGET_FILE:shearband> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/vtk_run)
add_test(NAME Movie.OneFramePerStateAtTheSizeAsked
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/test_movie.sh $<TARGET_FILE:shearband> ${CMAKE_CURRENT_BINARY_DIR}/vtk_run)
set_tests_properties(Vtk.FilesReadBackWithVtksOwnReaders Movie.OneFramePerStateAtTheSizeAsked PROPERTIES
                     FIXTURES_REQUIRED vtk_run SKIP_RETURN_CODE 77)

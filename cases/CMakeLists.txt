# The case layer as a library (tests link it) and the `shearband` executable.
add_library(shearband_cases
  # the front end's commands (main.cpp is the executable's own)
  app/bench.cpp
  app/compare_plot.cpp
  app/converge.cpp
  app/converge_plot.cpp
  app/converge_scenes.cpp
  app/csl.cpp
  app/key_probes.cpp
  app/key_sources.cpp
  app/keys.cpp
  app/report.cpp
  app/run.cpp
  app/stability.cpp
  app/stability_scenes.cpp
  app/sweep.cpp
  app/sweep_collect.cpp
  app/sweep_pool.cpp
  app/sweep_slurm.cpp
  app/sweep_spec.cpp
  # reading and validating case files
  input/case_common.cpp
  input/case_reader.cpp
  input/outputs_spec.cpp
  # specimens and the scenes they sit in
  specimens/biaxial_specimen.cpp
  specimens/sample_hex.cpp
  specimens/sample_random.cpp
  specimens/scene.cpp
  # test protocols
  protocols/biaxial_case.cpp
  protocols/biaxial_checkpoint.cpp
  protocols/biaxial_run.cpp
  protocols/biaxial_shear.cpp
  protocols/biaxial_states.cpp
  protocols/compression_case.cpp
  protocols/pressure_check.cpp
  protocols/stop_request.cpp
  # what a run writes
  outputs/biaxial_outputs.cpp
  outputs/biaxial_series.cpp
  outputs/checkpoint_json.cpp
  outputs/output.cpp
  outputs/outputs_bands.cpp
  outputs/outputs_csv.cpp
  outputs/outputs_fields.cpp
  outputs/outputs_figures.cpp
  outputs/outputs_movie.cpp
  outputs/outputs_vtk.cpp
  outputs/vtk_writer.cpp
)
target_include_directories(shearband_cases PUBLIC ${PROJECT_SOURCE_DIR})
# The heavy third-party headers, parsed once for the whole library.
target_precompile_headers(shearband_cases PRIVATE <toml++/toml.h> <nlohmann/json.hpp> <Eigen/Core> <vector> <string>)
# The code version written into figures (PNG metadata) and summaries.
target_compile_definitions(shearband_cases PRIVATE SHEARBAND_VERSION="${PROJECT_VERSION}")
target_link_libraries(shearband_cases PUBLIC shearband_core shearband_clumps shearband_analysis
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
if(SHEARBAND_RENDER)
  target_link_libraries(shearband_cases PUBLIC shearband_render)
  target_compile_definitions(shearband_cases PUBLIC SHEARBAND_HAVE_RENDER=1)
endif()

# `shearband --version`: the revision is stamped by the build
# (app/version_stamp.cmake), again whenever git's HEAD moves (.git/HEAD
# changes on a checkout, .git/logs/HEAD on every commit, reset and
# checkout) or a library is rebuilt (so the date is the last build's), with
# no reconfigure. A worktree or a source without .git is stamped once.
# git is looked for by the script, not here: it is no dependency of the
# build (tests/check_packages.sh would rightly ask deps.sh for it).
set(SHEARBAND_GIT_FILES "")
foreach(f HEAD logs/HEAD)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/.git AND EXISTS ${PROJECT_SOURCE_DIR}/.git/${f})
    list(APPEND SHEARBAND_GIT_FILES ${PROJECT_SOURCE_DIR}/.git/${f})
  endif()
endforeach()
set(SHEARBAND_LIBRARIES shearband_core shearband_clumps shearband_analysis shearband_cases)
if(SHEARBAND_RENDER)
  list(APPEND SHEARBAND_LIBRARIES shearband_render)
endif()
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/version_stamp.h
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/version_stamp.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/app/version_stamp.cmake
  DEPENDS app/version_stamp.cmake ${SHEARBAND_GIT_FILES} ${SHEARBAND_LIBRARIES}
  COMMENT "Stamping the source revision for shearband --version")

add_executable(shearband app/main.cpp app/version.cpp ${CMAKE_CURRENT_BINARY_DIR}/version_stamp.h)
target_include_directories(shearband PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(shearband PRIVATE SHEARBAND_VERSION="${PROJECT_VERSION}")
target_link_libraries(shearband PRIVATE shearband_cases CLI11::CLI11)

# cmake --install <build> --prefix <dir>: the program in bin/ and the case
# files with their folders' notes in share/shearband/cases/ (they name no
# other file, so they run from there as they do from the source tree;
# tests/test_install.sh checks every shipped case file is installed). The
# figures' font is the system's (fonts-dejavu-core, the path found at
# configure time, render/CMakeLists.txt) or SHEARBAND_FONT: nothing to install.
include(GNUInstallDirs)
install(TARGETS shearband RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY quick verification seed000 seed001 seed002 seed003 seed004
  DESTINATION ${CMAKE_INSTALL_DATADIR}/shearband/cases
  FILES_MATCHING PATTERN "*.toml" PATTERN "*.md")

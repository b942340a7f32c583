# The case layer as a library (tests link it) and the `shearband` executable.
add_library(shearband_cases
  # the front end's commands (main.cpp is the executable's own)
  app/bench.cpp
  app/compare_plot.cpp
  app/converge.cpp
  app/converge_plot.cpp
  app/converge_scenes.cpp
  app/csl.cpp
  app/report.cpp
  app/run.cpp
  app/stability.cpp
  app/stability_scenes.cpp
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

add_executable(shearband app/main.cpp)
target_link_libraries(shearband PRIVATE shearband_cases CLI11::CLI11)

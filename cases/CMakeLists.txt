# The case layer as a library (tests link it) and the `shearband` executable.
add_library(shearband_cases
  bench.cpp
  biaxial_case.cpp
  biaxial_outputs.cpp
  biaxial_run.cpp
  biaxial_states.cpp
  case_common.cpp
  case_reader.cpp
  csl.cpp
  compare_plot.cpp
  compression_case.cpp
  grain_pressure.cpp
  membrane.cpp
  output.cpp
  outputs_csv.cpp
  outputs_fields.cpp
  outputs_figures.cpp
  outputs_spec.cpp
  run.cpp
  sample_random.cpp
  sample_hex.cpp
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

add_executable(shearband main.cpp)
target_link_libraries(shearband PRIVATE shearband_cases CLI11::CLI11)

# Analysis layer (issue 6): plain functions over snapshots and series, and
# small accumulators (dissipation map, polar histogram). Reads core/ only.
add_library(shearband_analysis
  contact_stats.cpp
  convergence.cpp
  critical_state.cpp
  dissipation_binning.cpp
  dissipation_map.cpp
  effective_strain.cpp
  energy_ratios.cpp
  fabric.cpp
  local_strain.cpp
  polar_histogram.cpp
  rotation.cpp
  series.cpp
  shear_band.cpp
  snapshot.cpp
  stress.cpp
)
target_link_libraries(shearband_analysis PUBLIC shearband_core)

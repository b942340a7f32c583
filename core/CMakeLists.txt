add_library(shearband_core
  broadphase.cpp
  grain_pressure.cpp
  membrane.cpp
  world_bonds.cpp
  world_broadphase.cpp
  world_build.cpp
  world_contacts.cpp
  world_dashpots.cpp
  world_integrate.cpp
  world_io.cpp
  world_step.cpp
  world_time_step.cpp
  work_tracker.cpp
)
target_include_directories(shearband_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shearband_core PUBLIC Eigen3::Eigen PRIVATE box2d::box2d)
if(SHEARBAND_OPENMP AND OpenMP_CXX_FOUND)
  target_link_libraries(shearband_core PUBLIC OpenMP::OpenMP_CXX)
endif()

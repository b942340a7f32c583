shearband_test(test_core
  test_broadphase.cpp
  test_chunk_queue.cpp
  test_contact_law.cpp
  test_world.cpp
  test_kinematics.cpp
  test_contact_geometry.cpp
  test_bonds.cpp
  test_pair_set.cpp
  test_order.cpp
  test_rolling.cpp
  test_energy.cpp
  test_dashpots.cpp
  test_checkpoint.cpp
  test_controller.cpp
  test_grain_pressure.cpp
  test_membrane.cpp
  LIBS shearband_core)
# Its own executable: it replaces the global operator new to count allocations.
shearband_test(test_step_alloc test_step_alloc.cpp LIBS shearband_core)

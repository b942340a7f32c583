// Whether the contacts can carry a case's confining pressure, checked when
// the case is read, before any step (README.md "Design: Principles", bad
// input gets a clear error).
//
// A contact that carries the pressure p over one grain of diameter d (and
// thickness t) takes a force of about p d t: exactly so for a grain on a
// platen, p d t / sqrt(3) on average in a hexagonal packing. A linear
// spring k_n then overlaps by p d t / k_n, which is 2 p t / k_n of the
// grain's radius, whatever the grain's size. A run stops when an overlap
// exceeds world.max_overlap_ratio of the smaller radius (0.5 by default;
// core/world_contacts.cpp), so a pressure whose mean contact already
// overlaps that much cannot be reached: the run would stop in its
// preparation, after many steps, blaming a soft contact.
#pragma once

#include "cases/input/case_reader.h"
#include "cases/protocols/biaxial_case.h"

namespace sb::cases {

// overlap / radius of a contact of stiffness kn (N/m) carrying the
// pressure p (Pa) over one grain in a specimen of thickness t (m): 2 p t / kn.
double pressure_overlap_ratio(double pressure, double thickness, double kn);

// CaseError at boundary.pressure naming the contact (grain-grain,
// grain-platen, and grain-side wall or grain-membrane as the lateral
// boundary has it), its ratio, the limit and the fix, when the pressure
// would overlap one of them beyond world.max_overlap_ratio.
void check_pressure_carried(const CaseReader& r, const BiaxialCase& c);

}  // namespace sb::cases

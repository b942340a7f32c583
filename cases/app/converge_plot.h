// converge.png: the work-precision diagram of a `shearband converge`
// ladder (converge.h), drawn with the render layer's curves.
#pragma once

#include "cases/app/converge.h"

#include <filesystem>
#include <string>

namespace sb::cases {

// log10(error) against log10(wall time), one line per error measure, the
// reference run left out (its errors are 0); each point of the peak line
// is marked with its knob value. Only in a build with render/
// (SHEARBAND_HAVE_RENDER); std::runtime_error otherwise.
void draw_converge_plot(const std::filesystem::path& png, const std::string& case_name, const std::string& key,
                        const ConvergeResult& r);

}  // namespace sb::cases

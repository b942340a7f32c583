// `shearband --version`: the version, the source revision it was built
// from and the build date, e.g. "shearband 0.1.0 (git abc1234, built 2026-12-22)"
// or "shearband 0.1.0 (unknown revision, built 2026-12-22)" when the source was
// not a git checkout or git was not installed (cases/app/version_stamp.cmake).
#pragma once

#include <string>

namespace sb::cases {

std::string version_line();

}  // namespace sb::cases

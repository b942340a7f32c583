// Part of the executable only (cases/CMakeLists.txt): a new revision
// recompiles this file and relinks, nothing else.
#include "cases/app/version.h"

#include "version_stamp.h"  // generated in the build tree

namespace sb::cases {

std::string version_line() {
  return std::string("shearband ") + SHEARBAND_VERSION + " (" + SHEARBAND_REVISION + ", built " + SHEARBAND_BUILD_DATE +
         ")";
}

}  // namespace sb::cases

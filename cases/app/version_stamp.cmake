# Writes OUT, the header behind `shearband --version` (cases/app/version.cpp):
# the source revision and the build date. Run by the build (cases/CMakeLists.txt),
# never at configure time, so the revision follows HEAD without a reconfigure.
#   cmake -DSOURCE_DIR=<source> -DOUT=<header> -P version_stamp.cmake
# The revision is "git <short hash>" when SOURCE_DIR is a git checkout and git
# is installed (git is not a dependency: a machine without it, or a source
# tarball, gives "unknown revision"). The date honours SOURCE_DATE_EPOCH.
set(revision "unknown revision")
find_program(GIT git)
# SOURCE_DIR's own .git (a folder, or a worktree's file): a tarball unpacked
# inside some other checkout must not take that checkout's revision.
if(GIT AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" rev-parse --short=7 HEAD
    OUTPUT_VARIABLE hash OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE status)
  if(status EQUAL 0 AND hash MATCHES "^[0-9a-f]+$")
    set(revision "git ${hash}")
  endif()
endif()
string(TIMESTAMP date "%Y-%m-%d" UTC)
set(text "// Written by cases/app/version_stamp.cmake at build time.\n#define SHEARBAND_REVISION \"${revision}\"\n#define SHEARBAND_BUILD_DATE \"${date}\"\n")
file(WRITE "${OUT}" "${text}")

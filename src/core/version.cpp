// Version and provenance; the revision header is regenerated on every build
// by cmake/GitRevision.cmake (rewritten only when the revision changes).
#include "vbelt/core/version.hpp"

#include "vbelt_git_revision.h"

namespace vbelt {

const char* version() { return VBELT_VERSION; }

const char* git_revision() { return VBELT_GIT_REVISION; }

std::string version_string() {
  std::string s = std::string("vbeltcore ") + version();
  if (*git_revision() != '\0') s += std::string(" (git ") + git_revision() + ")";
  return s;
}

}  // namespace vbelt

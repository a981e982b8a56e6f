// vbeltcore — version and provenance of the library build.
#pragma once

#include <string>

namespace vbelt {

/// Release version of the library, "MAJOR.MINOR.PATCH" (CMake project version).
const char* version();

/// Git revision the library was built from: the abbreviated commit hash,
/// with "-dirty" appended when the work tree had uncommitted changes; empty
/// when the sources were not a git checkout (e.g. an sdist).
const char* git_revision();

/// "vbeltcore 0.1.0 (git abc123def456)" or "vbeltcore 0.1.0".
std::string version_string();

}  // namespace vbelt

#pragma once
/// \file SourceId.hpp
/// Which sources the running binary was built from, so that a result (run.json, `floesph
/// --version`) names the code that made it.

namespace floe::app {

/// The git commit of the sources at build time (12 hex digits), "-dirty" appended when
/// tracked files differed from it, or "unknown" (no git, or not a checkout). Refreshed at
/// every build by cmake/SourceId.cmake.
const char* sourceId();

} // namespace floe::app

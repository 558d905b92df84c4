#include "apps/SourceId.hpp"

// Generated into the build tree at every build (cmake/SourceId.cmake); only this file
// includes it, so a new commit recompiles this file alone.
#include "SourceIdGenerated.hpp"

namespace floe::app {

const char* sourceId() {
    return FLOESPH_SOURCE_ID;
}

} // namespace floe::app

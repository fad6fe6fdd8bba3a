#include "core/version.h"

#include "porca_build_version.h"

namespace porca::core {

const char* build_version() { return PORCA_BUILD_VERSION; }
const char* protocol_version() { return PORCA_PROTOCOL_VERSION; }

}  // namespace porca::core

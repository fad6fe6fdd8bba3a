// The version of this binary: the source tree's `git describe` when it was built ("-dirty" with
// changes outside results/ and runs/), compiled in by cmake/version.cmake. `porca --version`
// prints it and every manifest records it, so a result names the code that made it even when
// the tree has moved on since.
#pragma once

namespace porca::core {

const char* build_version();
/// The commit that last changed docs/PROTOCOL.md when this binary was built ("-dirty" when the
/// file had uncommitted changes, "none" without it): the protocol a result made by it follows.
const char* protocol_version();

}  // namespace porca::core

// What `hwsim --version` prints: the project's version, the commit it was
// built from and the compiler, captured when it was built
// (host/cli/version.cmake writes the definition).
#pragma once

namespace hwsim::host {

/// "hwsim 0.1 (commit 1a2b3c4, GNU 12.2.0, Release)"
const char* version_text();

} // namespace hwsim::host

#pragma once
// The version of this build and the commit it was made from, for `flexarm --version` and the
// FMUs' generationTool: "0.1.0 (commit 2cad7ba3f1e2)", "0.1.0 (commit 2cad7ba3f1e2, with
// uncommitted changes)" or "0.1.0 (built outside git: no commit recorded)". Defined by a file the
// build writes (cmake/flexarm_build_version.cmake), linked from the flexarm_build_version library.

namespace flexarm {

const char* buildVersion();

}  // namespace flexarm

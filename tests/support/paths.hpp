#pragma once

namespace moorsim::testing {

/// The shared reference folder (../shared beside the project root, CMake's MOORSIM_SHARED_DIR).
const char* shared_dir();
/// The project's root folder.
const char* source_dir();

}  // namespace moorsim::testing

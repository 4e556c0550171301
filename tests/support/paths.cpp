// The folders the tests read data from, compiled into this one source only: every other test source
// stays free of absolute paths, so that ccache shares its objects across clones at other paths.
#include "support/paths.hpp"

namespace moorsim::testing {

const char* shared_dir() {
  return MOORSIM_SHARED_DIR;
}

const char* source_dir() {
  return MOORSIM_SOURCE_DIR;
}

}  // namespace moorsim::testing

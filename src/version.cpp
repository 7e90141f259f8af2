// Beyond the paper: the library's version (include/cadseg/version.h).
#include "cadseg/version.h"

namespace cadseg {

const char* version() { return CADSEG_VERSION_STRING; }

}  // namespace cadseg

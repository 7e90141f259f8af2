// cadseg::Error — the one exception type the library throws at file and
// parameter boundaries. Its message says what is wrong and what to do.
#pragma once
#include <stdexcept>
#include <string>

namespace cadseg {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace cadseg

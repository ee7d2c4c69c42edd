// Error types shared by every module.
//
// InputError means "the user gave us something wrong" (a file, a flag, an image,
// a byte stream): the CLI reports its message and exits 2. Every message names
// what was wrong (file, key path, value) and what was expected. Any other
// exception is a runtime failure: the CLI exits 1.
#pragma once

#include <stdexcept>
#include <string>

namespace robocop {

class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace robocop

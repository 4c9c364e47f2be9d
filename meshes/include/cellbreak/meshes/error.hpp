// The one exception type for bad input across cellbreak: a message meant to be printed
// as a single line by the CLI ("cellbreak: <file>: <field>: <what>") before a non-zero
// exit. Solvers and readers throw it; nothing else catches it but app/.
#pragma once

#include <stdexcept>
#include <string>

namespace cellbreak {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cellbreak

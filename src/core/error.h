#pragma once
#include <stdexcept>
#include <string>

namespace sph {

// A mistake in what the user typed. The message names the command, what was expected and
// what was given; `word` is the index of the offending word on the command line (-1 when the
// whole line is at fault), so the shell can put a caret under it.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message, int word = -1)
      : std::runtime_error(message), word_(word) {}
  int word() const { return word_; }

  // An error found while reading the raw line (a bad `$` substitution): the caret goes under
  // this character offset of the line as read instead of under a word.
  static InputError atColumn(const std::string& message, size_t column) {
    InputError e(message);
    e.column_ = static_cast<long>(column);
    return e;
  }
  long column() const { return column_; }

 private:
  int word_;
  long column_ = -1;
};

// A run that went wrong (a NaN, a lost particle, a step above the stability limit). The
// message names the step, the particle and the quantity.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by `quit`/`exit`: unwinds the interpreter and ends sph with this status.
struct QuitRequest {
  int status = 0;
};

}  // namespace sph

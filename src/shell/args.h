#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sph {

// The words of one command line, with checked accessors. Every accessor that fails throws an
// InputError of the form "<context>: expected <what>, got '<word>'" that points at the word,
// so handlers validate everything before they change any state.
class Args {
 public:
  explicit Args(std::vector<std::string> words);

  size_t size() const { return words_.size(); }
  const std::string& operator[](size_t i) const { return words_.at(i); }
  const std::vector<std::string>& words() const { return words_; }
  const std::string& command() const { return words_.front(); }

  // The same words, with messages prefixed by e.g. "pair_style sph" instead of "pair_style".
  Args withContext(std::string context) const;
  const std::string& context() const { return context_; }

  // Throws unless first..size() holds between min and max words (max < 0: no limit).
  void expectCount(size_t first, size_t min, long max, std::string_view usage) const;

  double real(size_t i, std::string_view what) const;
  double positiveReal(size_t i, std::string_view what) const;
  double nonNegativeReal(size_t i, std::string_view what) const;
  std::int64_t integer(size_t i, std::string_view what) const;
  std::int64_t positiveInteger(size_t i, std::string_view what) const;
  std::int64_t nonNegativeInteger(size_t i, std::string_view what) const;
  // Word i must be one of `choices`; returns its index in `choices`.
  size_t choice(size_t i, const std::vector<std::string_view>& choices,
                std::string_view what) const;
  // Word i, which must exist.
  const std::string& word(size_t i, std::string_view what) const;

  // "<context>: expected <what>, got '<word i>'" (or "got nothing" past the end).
  [[noreturn]] void fail(size_t i, std::string_view what) const;
  // "<context>: <message>" pointing at word i.
  [[noreturn]] void failWith(size_t i, std::string_view message) const;

 private:
  std::vector<std::string> words_;
  std::string context_;
};

}  // namespace sph

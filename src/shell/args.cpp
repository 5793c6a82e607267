#include "shell/args.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/parse_number.h"

namespace sph {

Args::Args(std::vector<std::string> words) : words_(std::move(words)) {
  if (words_.empty()) words_.emplace_back();
  context_ = words_.front();
}

Args Args::withContext(std::string context) const {
  Args copy = *this;
  copy.context_ = std::move(context);
  return copy;
}

void Args::fail(size_t i, std::string_view what) const {
  if (i >= words_.size()) {
    throw InputError(fmt::format("{}: expected {}, got nothing", context_, what),
                     static_cast<int>(words_.size()));
  }
  throw InputError(fmt::format("{}: expected {}, got '{}'", context_, what, words_[i]),
                   static_cast<int>(i));
}

void Args::failWith(size_t i, std::string_view message) const {
  throw InputError(fmt::format("{}: {}", context_, message),
                   static_cast<int>(std::min(i, words_.size())));
}

void Args::expectCount(size_t first, size_t min, long max, std::string_view usage) const {
  const size_t n = words_.size() > first ? words_.size() - first : 0;
  if (n < min) {
    throw InputError(
        fmt::format("{}: expected {}, got {} argument{}", context_, usage, n, n == 1 ? "" : "s"),
        static_cast<int>(words_.size()));
  }
  if (max >= 0 && n > static_cast<size_t>(max)) {
    throw InputError(
        fmt::format("{}: expected {}, got {} argument{} (unexpected '{}')", context_, usage, n,
                    n == 1 ? "" : "s", words_[first + static_cast<size_t>(max)]),
        static_cast<int>(first + static_cast<size_t>(max)));
  }
}

const std::string& Args::word(size_t i, std::string_view what) const {
  if (i >= words_.size()) fail(i, what);
  return words_[i];
}

double Args::real(size_t i, std::string_view what) const {
  const auto value = parseReal(word(i, what));
  if (!value) fail(i, what);
  return *value;
}

double Args::positiveReal(size_t i, std::string_view what) const {
  const double value = real(i, what);
  if (!(value > 0.0)) fail(i, what);
  return value;
}

double Args::nonNegativeReal(size_t i, std::string_view what) const {
  const double value = real(i, what);
  if (!(value >= 0.0)) fail(i, what);
  return value;
}

std::int64_t Args::integer(size_t i, std::string_view what) const {
  const auto value = parseInteger(word(i, what));
  if (!value) fail(i, what);
  return *value;
}

std::int64_t Args::positiveInteger(size_t i, std::string_view what) const {
  const auto value = integer(i, what);
  if (value <= 0) fail(i, what);
  return value;
}

std::int64_t Args::nonNegativeInteger(size_t i, std::string_view what) const {
  const auto value = integer(i, what);
  if (value < 0) fail(i, what);
  return value;
}

size_t Args::choice(size_t i, const std::vector<std::string_view>& choices,
                    std::string_view what) const {
  const std::string& w = word(i, what);
  for (size_t k = 0; k < choices.size(); ++k) {
    if (w == choices[k]) return k;
  }
  fail(i, what);
}

}  // namespace sph

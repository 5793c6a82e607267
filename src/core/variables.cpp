#include "core/variables.h"

#include <fmt/format.h>

#include <cctype>

#include "core/error.h"

namespace sph {

std::string_view variableStyleName(VariableStyle style) {
  switch (style) {
    case VariableStyle::Index:
      return "index";
    case VariableStyle::Loop:
      return "loop";
    case VariableStyle::Equal:
      return "equal";
    case VariableStyle::String:
      return "string";
    case VariableStyle::Atom:
      return "atom";
  }
  return "?";
}

std::string Variable::text() const {
  switch (style) {
    case VariableStyle::Index:
    case VariableStyle::String:
      return values.at(current);
    case VariableStyle::Loop: {
      const std::int64_t value = loopFirst + static_cast<std::int64_t>(current);
      if (!pad) return std::to_string(value);
      const size_t width = std::to_string(loopLast).size();
      return fmt::format("{:0{}d}", value, width);
    }
    case VariableStyle::Equal:
    case VariableStyle::Atom:
      return expression ? expression->text() : "";
  }
  return "";
}

bool Variables::define(const std::string& name, Variable variable) {
  auto it = variables_.find(name);
  if (it != variables_.end()) {
    if (it->second.style != variable.style) {
      throw InputError(
          fmt::format("variable: '{}' is already a {} variable; delete it before "
                      "defining it as {}",
                      name, variableStyleName(it->second.style), variableStyleName(variable.style)),
          2);
    }
    if (variable.style == VariableStyle::Index || variable.style == VariableStyle::Loop) {
      return false;
    }
    it->second = std::move(variable);
    return true;
  }
  variables_.emplace(name, std::move(variable));
  return true;
}

bool Variables::remove(const std::string& name) {
  return variables_.erase(name) > 0;
}

const Variable* Variables::find(const std::string& name) const {
  auto it = variables_.find(name);
  return it == variables_.end() ? nullptr : &it->second;
}

bool Variables::advance(const std::string& name) {
  auto it = variables_.find(name);
  if (it == variables_.end()) return false;
  Variable& v = it->second;
  const size_t count = v.style == VariableStyle::Loop
                           ? static_cast<size_t>(v.loopLast - v.loopFirst + 1)
                           : v.values.size();
  if (v.current + 1 < count) {
    ++v.current;
    return true;
  }
  variables_.erase(it);
  return false;
}

std::vector<std::string> Variables::names() const {
  std::vector<std::string> out;
  for (const auto& [name, v] : variables_) out.push_back(name);
  return out;
}

bool isVariableName(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

}  // namespace sph

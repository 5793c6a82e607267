#include "app/session.h"

#include <fmt/format.h>

#include "app/session_host.h"
#include "core/error.h"
#include "shell/interpreter.h"
#include "shell/substitute.h"

namespace sph {

Session::Session(const Registry& registry)
    : registry_(registry),
      host_(std::make_unique<SessionExpressionHost>(*this)),
      interpreter_(std::make_unique<Interpreter>(*this)) {}

Session::~Session() = default;

double Session::evaluate(const std::string& expression) {
  try {
    return Expression::parse(expression).evaluate(*host_);
  } catch (const ExpressionError& e) {
    throw InputError(fmt::format("in expression '{}': {}", expression, e.what()));
  }
}

std::string Session::variableText(const std::string& name) {
  const Variable* v = variables_.find(name);
  if (!v) throw InputError(fmt::format("substitution: undefined variable '{}'", name));
  switch (v->style) {
    case VariableStyle::Equal:
      try {
        return formatNumber(v->expression->evaluate(*host_), "");
      } catch (const ExpressionError& e) {
        throw InputError(fmt::format("variable '{}' = '{}': {}", name, v->text(), e.what()));
      }
    case VariableStyle::Atom:
      throw InputError(fmt::format(
          "substitution: '{}' is an atom-style variable, one value per particle; use it as v_{} "
          "in set, velocity or a dump",
          name, name));
    default:
      return v->text();
  }
}

std::string Session::substitute(std::string_view text) {
  SubstitutionRules rules;
  rules.variable = [this](const std::string& name) { return variableText(name); };
  rules.immediate = [this](const std::string& expression, const std::string& format) {
    return formatNumber(evaluate(expression), format);
  };
  return substituteVariables(text, rules);
}

void Session::clear() {
  system_ = System();
}

}  // namespace sph

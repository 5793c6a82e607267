#pragma once
#include <set>
#include <string>

#include "core/expression.h"

namespace sph {

class Session;

// Answers expressions' questions from a session: variables (with a guard against a variable
// that refers to itself), thermo keywords, group functions and reductions over particles.
class SessionExpressionHost : public ExpressionHost {
 public:
  explicit SessionExpressionHost(Session& session) : session_(session) {}
  double variable(const std::string& name) override;
  double variableAt(const std::string& name, size_t i) override;
  std::optional<double> keyword(const std::string& name) override;
  double groupFunction(GroupFunction fn, const std::string& group, const std::string& arg) override;
  double reduce(ReduceOp op, const std::string& group, ParticleField field) override;
  double particleField(ParticleField field, size_t i) override;

 private:
  // Evaluates the expression of variable `name` once, guarding against self-reference.
  template <typename Evaluate>
  double evaluateVariable(const std::string& name, Evaluate&& evaluate);
  std::uint32_t groupBit(const std::string& group) const;

  Session& session_;
  std::set<std::string> evaluating_;
};

}  // namespace sph

#pragma once
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sph {

// An error in an expression: a parse error or an evaluation error (division by zero, ...).
// position() is the 0-based character offset in the expression text where the problem is.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(const std::string& message, size_t position);
  size_t position() const;

 private:
  size_t position_;
};

enum class ParticleField { X, Y, Z, VX, VY, VZ, Rho, P, E, Mass, Id, Type };
enum class GroupFunction { Count, Mass, Xcm, Vcm, Bound, Ke };
enum class ReduceOp { Max, Min, Avg, Sum };

// Names as users type them: "x" "y" "z" "vx" "vy" "vz" "rho" "p" "e" "mass" "id" "type".
std::optional<ParticleField> particleFieldFromName(std::string_view name);
std::string_view particleFieldName(ParticleField f);

// What an expression asks of the rest of the program. The engine implements it.
class ExpressionHost {
 public:
  virtual ~ExpressionHost() = default;
  // v_NAME where a single number is needed (equal-style variables).
  virtual double variable(const std::string& name) = 0;
  // v_NAME inside a per-particle evaluation, for particle i.
  virtual double variableAt(const std::string& name, size_t i) = 0;
  // Thermo keywords (step time dt atoms ke ...): nullopt when `name` is not one.
  virtual std::optional<double> keyword(const std::string& name) = 0;
  // count(G) mass(G) ke(G): arg is "". xcm(G,x) vcm(G,y): arg "x"/"y"/"z".
  // bound(G,xmin): arg one of xmin xmax ymin ymax zmin zmax.
  virtual double groupFunction(GroupFunction fn, const std::string& group,
                               const std::string& arg) = 0;
  // reduce(max,G,rho) etc.
  virtual double reduce(ReduceOp op, const std::string& group, ParticleField field) = 0;
  // A particle field of particle i (only called from evaluateAt).
  virtual double particleField(ParticleField field, size_t i) = 0;
};

// A parsed expression, evaluated as often as needed (equal-style variables are evaluated
// each time they are used; atom-style variables once per particle). Copies share the tree.
// A default-constructed Expression is empty and throws when evaluated.
class Expression {
 public:
  static Expression parse(std::string_view text);  // throws ExpressionError
  const std::string& text() const;
  bool usesParticleFields() const;  // mentions x, y, ..., type directly
  // Throws ExpressionError if it uses particle fields.
  double evaluate(ExpressionHost& host) const;
  double evaluateAt(ExpressionHost& host, size_t i) const;  // per-particle value for particle i

  struct Node;  // the syntax tree, defined in expression.cpp

 private:
  std::string text_;
  std::shared_ptr<const Node> root_;
  bool usesFields_ = false;
  size_t firstFieldPosition_ = 0;  // where the first particle field is, for the error
  std::string firstFieldName_;
};

}  // namespace sph

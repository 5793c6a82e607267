#include "core/expression.h"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <utility>
#include <vector>

namespace sph {

ExpressionError::ExpressionError(const std::string& message, size_t position)
    : std::runtime_error(message), position_(position) {}

size_t ExpressionError::position() const {
  return position_;
}

namespace {

constexpr std::array<std::pair<std::string_view, ParticleField>, 12> kFieldNames{{
    {"x", ParticleField::X},
    {"y", ParticleField::Y},
    {"z", ParticleField::Z},
    {"vx", ParticleField::VX},
    {"vy", ParticleField::VY},
    {"vz", ParticleField::VZ},
    {"rho", ParticleField::Rho},
    {"p", ParticleField::P},
    {"e", ParticleField::E},
    {"mass", ParticleField::Mass},
    {"id", ParticleField::Id},
    {"type", ParticleField::Type},
}};

enum class NodeKind { Number, Negate, Not, Binary, Call, Variable, Keyword, Field, Group, Reduce };

enum class BinaryOp { Pow, Mul, Div, Mod, Add, Sub, Lt, Le, Gt, Ge, Eq, Ne, And, Or };

enum class MathFunction {
  Sqrt,
  Exp,
  Ln,
  Log,
  Abs,
  Sin,
  Cos,
  Tan,
  Asin,
  Acos,
  Atan,
  Atan2,
  Floor,
  Ceil,
  Round,
  Min,
  Max
};

struct MathFunctionInfo {
  std::string_view name;
  MathFunction fn;
  int arity;
};

constexpr std::array<MathFunctionInfo, 17> kMathFunctions{{
    {"sqrt", MathFunction::Sqrt, 1},
    {"exp", MathFunction::Exp, 1},
    {"ln", MathFunction::Ln, 1},
    {"log", MathFunction::Log, 1},
    {"abs", MathFunction::Abs, 1},
    {"sin", MathFunction::Sin, 1},
    {"cos", MathFunction::Cos, 1},
    {"tan", MathFunction::Tan, 1},
    {"asin", MathFunction::Asin, 1},
    {"acos", MathFunction::Acos, 1},
    {"atan", MathFunction::Atan, 1},
    {"atan2", MathFunction::Atan2, 2},
    {"floor", MathFunction::Floor, 1},
    {"ceil", MathFunction::Ceil, 1},
    {"round", MathFunction::Round, 1},
    {"min", MathFunction::Min, 2},
    {"max", MathFunction::Max, 2},
}};

struct GroupFunctionInfo {
  std::string_view name;
  GroupFunction fn;
  int arity;  // including the group name
};

constexpr std::array<GroupFunctionInfo, 6> kGroupFunctions{{
    {"count", GroupFunction::Count, 1},
    {"mass", GroupFunction::Mass, 1},
    {"ke", GroupFunction::Ke, 1},
    {"xcm", GroupFunction::Xcm, 2},
    {"vcm", GroupFunction::Vcm, 2},
    {"bound", GroupFunction::Bound, 2},
}};

std::string_view binaryOpSymbol(BinaryOp op) {
  switch (op) {
    case BinaryOp::Pow:
      return "^";
    case BinaryOp::Mul:
      return "*";
    case BinaryOp::Div:
      return "/";
    case BinaryOp::Mod:
      return "%";
    case BinaryOp::Add:
      return "+";
    case BinaryOp::Sub:
      return "-";
    case BinaryOp::Lt:
      return "<";
    case BinaryOp::Le:
      return "<=";
    case BinaryOp::Gt:
      return ">";
    case BinaryOp::Ge:
      return ">=";
    case BinaryOp::Eq:
      return "==";
    case BinaryOp::Ne:
      return "!=";
    case BinaryOp::And:
      return "&&";
    case BinaryOp::Or:
      return "||";
  }
  return "?";
}

std::string_view mathFunctionName(MathFunction fn) {
  for (const auto& info : kMathFunctions)
    if (info.fn == fn) return info.name;
  return "?";
}

std::string formatNumber(double v) {
  return fmt::format("{}", v);
}

bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

}  // namespace

// One node of the syntax tree. Which members matter depends on `kind`.
struct Expression::Node {
  NodeKind kind = NodeKind::Number;
  size_t pos = 0;  // where the node starts (the operator for unary/binary nodes)
  double value = 0.0;
  BinaryOp op = BinaryOp::Add;
  MathFunction fn = MathFunction::Sqrt;
  ParticleField field = ParticleField::X;
  GroupFunction groupFn = GroupFunction::Count;
  ReduceOp reduceOp = ReduceOp::Sum;
  std::string name;  // variable or keyword name, or the group of a group function/reduce
  std::string arg;   // the second argument of xcm/vcm/bound
  std::unique_ptr<const Node> left, right;
};

std::optional<ParticleField> particleFieldFromName(std::string_view name) {
  for (const auto& [fieldName, field] : kFieldNames)
    if (fieldName == name) return field;
  return std::nullopt;
}

std::string_view particleFieldName(ParticleField f) {
  for (const auto& [fieldName, field] : kFieldNames)
    if (field == f) return fieldName;
  return "?";
}

namespace {

using Node = Expression::Node;
using NodePtr = std::unique_ptr<const Node>;

enum class TokenType { Number, Name, Op, LParen, RParen, Comma, End };

struct Token {
  TokenType type = TokenType::End;
  std::string_view text;
  size_t pos = 0;
  double value = 0.0;
};

// Recursive-descent parser with a lazy lexer, so that group-function arguments (group
// names such as "2d") can be read as raw words instead of tokens.
class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  // Parses the whole text into a tree; throws ExpressionError on any syntax error.
  NodePtr parseAll() {
    if (peek().type == TokenType::End) throw ExpressionError("empty expression", 0);
    NodePtr root = parseOr();
    const Token& t = peek();
    if (t.type != TokenType::End)
      throw ExpressionError(fmt::format("unexpected '{}'", t.text), t.pos);
    return root;
  }

  bool usesFields = false;
  size_t firstFieldPos = 0;
  std::string firstFieldName;

 private:
  std::string_view text_;
  size_t pos_ = 0;
  std::optional<Token> cached_;

  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  // How a token is named in messages.
  static std::string describe(const Token& t) {
    if (t.type == TokenType::End) return "end of expression";
    return fmt::format("'{}'", t.text);
  }

  // How the raw character at `pos_` is named in messages.
  std::string describeHere() const {
    if (pos_ >= text_.size()) return "end of expression";
    return fmt::format("'{}'", text_[pos_]);
  }

  const Token& peek() {
    if (!cached_) cached_ = lex();
    return *cached_;
  }

  Token next() {
    Token t = peek();
    cached_.reset();
    return t;
  }

  bool peekOp(std::string_view op) {
    const Token& t = peek();
    return t.type == TokenType::Op && t.text == op;
  }

  // Reads the next token from the text.
  Token lex() {
    skipSpace();
    Token t;
    t.pos = pos_;
    if (pos_ >= text_.size()) return t;
    char c = text_[pos_];
    if (isDigit(c) || (c == '.' && pos_ + 1 < text_.size() && isDigit(text_[pos_ + 1])))
      return lexNumber();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t start = pos_;
      while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
      t.type = TokenType::Name;
      t.text = text_.substr(start, pos_ - start);
      return t;
    }
    auto single = [&](TokenType type) {
      t.type = type;
      t.text = text_.substr(pos_, 1);
      ++pos_;
      return t;
    };
    if (c == '(') return single(TokenType::LParen);
    if (c == ')') return single(TokenType::RParen);
    if (c == ',') return single(TokenType::Comma);
    for (std::string_view op : {"<=", ">=", "==", "!=", "&&", "||"}) {
      if (text_.substr(pos_, 2) == op) {
        t.type = TokenType::Op;
        t.text = text_.substr(pos_, 2);
        pos_ += 2;
        return t;
      }
    }
    if (std::string_view("^*/%+-!<>").find(c) != std::string_view::npos)
      return single(TokenType::Op);
    if (c == '=') throw ExpressionError("unexpected character '=' (use '==' to compare)", pos_);
    if (c == '&') throw ExpressionError("unexpected character '&' (use '&&')", pos_);
    if (c == '|') throw ExpressionError("unexpected character '|' (use '||')", pos_);
    throw ExpressionError(fmt::format("unexpected character '{}'", c), pos_);
  }

  // Reads a number: digits, an optional fraction and an optional exponent. Anything that
  // sticks to it (a letter, a second '.') makes the whole word an invalid number.
  Token lexNumber() {
    size_t start = pos_;
    auto digits = [&] {
      size_t n = 0;
      while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_, ++n;
      return n;
    };
    auto fail = [&] {
      while (pos_ < text_.size() && (isNameChar(text_[pos_]) || text_[pos_] == '.')) ++pos_;
      throw ExpressionError(fmt::format("invalid number '{}'", text_.substr(start, pos_ - start)),
                            start);
    };
    digits();
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      digits();
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (digits() == 0) fail();
    }
    if (pos_ < text_.size() && (isNameChar(text_[pos_]) || text_[pos_] == '.')) fail();
    Token t;
    t.type = TokenType::Number;
    t.pos = start;
    t.text = text_.substr(start, pos_ - start);
    t.value = std::strtod(std::string(t.text).c_str(), nullptr);
    if (!std::isfinite(t.value))
      throw ExpressionError(fmt::format("number '{}' is out of range", t.text), start);
    return t;
  }

  static NodePtr makeBinary(BinaryOp op, size_t pos, NodePtr left, NodePtr right) {
    auto n = std::make_unique<Node>();
    n->kind = NodeKind::Binary;
    n->op = op;
    n->pos = pos;
    n->left = std::move(left);
    n->right = std::move(right);
    return n;
  }

  // Parses a left-associative chain of the operators in `ops` over operands from `operand`.
  template <size_t N>
  NodePtr parseChain(const std::array<std::pair<std::string_view, BinaryOp>, N>& ops,
                     NodePtr (Parser::*operand)()) {
    NodePtr left = (this->*operand)();
    for (;;) {
      const Token& t = peek();
      if (t.type != TokenType::Op) return left;
      bool matched = false;
      for (const auto& [symbol, op] : ops) {
        if (t.text == symbol) {
          size_t pos = next().pos;
          left = makeBinary(op, pos, std::move(left), (this->*operand)());
          matched = true;
          break;
        }
      }
      if (!matched) return left;
    }
  }

  NodePtr parseOr() {
    static constexpr std::array<std::pair<std::string_view, BinaryOp>, 1> ops{
        {{"||", BinaryOp::Or}}};
    return parseChain(ops, &Parser::parseAnd);
  }

  NodePtr parseAnd() {
    static constexpr std::array<std::pair<std::string_view, BinaryOp>, 1> ops{
        {{"&&", BinaryOp::And}}};
    return parseChain(ops, &Parser::parseEquality);
  }

  NodePtr parseEquality() {
    static constexpr std::array<std::pair<std::string_view, BinaryOp>, 2> ops{
        {{"==", BinaryOp::Eq}, {"!=", BinaryOp::Ne}}};
    return parseChain(ops, &Parser::parseRelational);
  }

  NodePtr parseRelational() {
    static constexpr std::array<std::pair<std::string_view, BinaryOp>, 4> ops{
        {{"<", BinaryOp::Lt}, {"<=", BinaryOp::Le}, {">", BinaryOp::Gt}, {">=", BinaryOp::Ge}}};
    return parseChain(ops, &Parser::parseAdditive);
  }

  NodePtr parseAdditive() {
    static constexpr std::array<std::pair<std::string_view, BinaryOp>, 2> ops{
        {{"+", BinaryOp::Add}, {"-", BinaryOp::Sub}}};
    return parseChain(ops, &Parser::parseMultiplicative);
  }

  NodePtr parseMultiplicative() {
    static constexpr std::array<std::pair<std::string_view, BinaryOp>, 3> ops{
        {{"*", BinaryOp::Mul}, {"/", BinaryOp::Div}, {"%", BinaryOp::Mod}}};
    return parseChain(ops, &Parser::parseUnary);
  }

  // Unary minus, plus and not; they bind more loosely than '^' (-2^2 is -4).
  NodePtr parseUnary() {
    if (peekOp("-") || peekOp("!")) {
      Token t = next();
      auto n = std::make_unique<Node>();
      n->kind = t.text == "-" ? NodeKind::Negate : NodeKind::Not;
      n->pos = t.pos;
      n->left = parseUnary();
      return n;
    }
    if (peekOp("+")) {
      next();
      return parseUnary();
    }
    return parsePower();
  }

  // '^' is right-associative and its exponent may carry a sign: 2^3^2 = 512, 2^-1 = 0.5.
  NodePtr parsePower() {
    NodePtr base = parsePrimary();
    if (!peekOp("^")) return base;
    size_t pos = next().pos;
    return makeBinary(BinaryOp::Pow, pos, std::move(base), parseUnary());
  }

  // Expects the ')' that closes a parenthesis or an argument list.
  void expectClose() {
    const Token& t = peek();
    if (t.type == TokenType::RParen) {
      next();
      return;
    }
    if (t.type == TokenType::End) throw ExpressionError("missing ')'", t.pos);
    throw ExpressionError(fmt::format("expected ')' but found {}", describe(t)), t.pos);
  }

  NodePtr parsePrimary() {
    Token t = next();
    if (t.type == TokenType::Number) {
      auto n = std::make_unique<Node>();
      n->kind = NodeKind::Number;
      n->pos = t.pos;
      n->value = t.value;
      return n;
    }
    if (t.type == TokenType::LParen) {
      NodePtr inner = parseOr();
      expectClose();
      return inner;
    }
    if (t.type == TokenType::Name) {
      if (peek().type == TokenType::LParen) {
        next();
        return parseCall(t);
      }
      return parseName(t);
    }
    throw ExpressionError(fmt::format("expected a number, a name or '(' but found {}", describe(t)),
                          t.pos);
  }

  // A bare name: a constant, v_NAME, a particle field or a thermo keyword.
  NodePtr parseName(const Token& t) {
    auto n = std::make_unique<Node>();
    n->pos = t.pos;
    std::string_view name = t.text;
    auto constant = [&](double v) {
      n->kind = NodeKind::Number;
      n->value = v;
      return std::move(n);
    };
    if (name == "PI") return constant(std::numbers::pi);
    if (name == "true" || name == "yes" || name == "on") return constant(1.0);
    if (name == "false" || name == "no" || name == "off") return constant(0.0);
    if (name.starts_with("v_")) {
      if (name.size() == 2) throw ExpressionError("missing variable name after 'v_'", t.pos);
      n->kind = NodeKind::Variable;
      n->name = std::string(name.substr(2));
      return n;
    }
    if (auto field = particleFieldFromName(name)) {
      n->kind = NodeKind::Field;
      n->field = *field;
      if (!usesFields) {
        usesFields = true;
        firstFieldPos = t.pos;
        firstFieldName = std::string(name);
      }
      return n;
    }
    n->kind = NodeKind::Keyword;
    n->name = std::string(name);
    return n;
  }

  static void checkArity(const Token& fn, int expected, size_t got) {
    if (got == static_cast<size_t>(expected)) return;
    throw ExpressionError(fmt::format("function '{}' expects {} argument{} but got {}", fn.text,
                                      expected, expected == 1 ? "" : "s", got),
                          fn.pos);
  }

  // A call NAME( ... ); the '(' has been read.
  NodePtr parseCall(const Token& fn) {
    for (const auto& info : kMathFunctions)
      if (info.name == fn.text) return parseMathCall(fn, info);
    for (const auto& info : kGroupFunctions)
      if (info.name == fn.text) return parseGroupCall(fn, info);
    if (fn.text == "reduce") return parseReduce(fn);
    throw ExpressionError(fmt::format("unknown function '{}'", fn.text), fn.pos);
  }

  NodePtr parseMathCall(const Token& fn, const MathFunctionInfo& info) {
    std::vector<NodePtr> args;
    if (peek().type != TokenType::RParen) {
      args.push_back(parseOr());
      while (peek().type == TokenType::Comma) {
        next();
        args.push_back(parseOr());
      }
    }
    const Token& t = peek();
    if (t.type == TokenType::End) throw ExpressionError("missing ')'", t.pos);
    if (t.type != TokenType::RParen)
      throw ExpressionError(fmt::format("expected ',' or ')' but found {}", describe(t)), t.pos);
    next();
    checkArity(fn, info.arity, args.size());
    auto n = std::make_unique<Node>();
    n->kind = NodeKind::Call;
    n->pos = fn.pos;
    n->fn = info.fn;
    n->left = std::move(args[0]);
    if (args.size() > 1) n->right = std::move(args[1]);
    return n;
  }

  struct Word {
    std::string text;
    size_t pos;
  };

  // The comma-separated words of a group function or reduce call, up to and including the
  // closing ')'; the '(' has been read.
  std::vector<Word> readWords(const Token& fn) {
    std::vector<Word> words;
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == ')') {
      ++pos_;
      return words;
    }
    for (;;) {
      skipSpace();
      size_t start = pos_;
      while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
      if (pos_ == start)
        throw ExpressionError(
            fmt::format("expected a name in {}() but found {}", fn.text, describeHere()), pos_);
      words.push_back({std::string(text_.substr(start, pos_ - start)), start});
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == ')') {
        ++pos_;
        return words;
      }
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ >= text_.size()) throw ExpressionError("missing ')'", pos_);
      throw ExpressionError(
          fmt::format("expected ',' or ')' in {}() but found {}", fn.text, describeHere()), pos_);
    }
  }

  // count(G) mass(G) ke(G) xcm(G,dim) vcm(G,dim) bound(G,limit).
  NodePtr parseGroupCall(const Token& fn, const GroupFunctionInfo& info) {
    std::vector<Word> words = readWords(fn);
    checkArity(fn, info.arity, words.size());
    auto n = std::make_unique<Node>();
    n->kind = NodeKind::Group;
    n->pos = fn.pos;
    n->groupFn = info.fn;
    n->name = words[0].text;
    if (info.arity == 2) {
      const Word& arg = words[1];
      if (info.fn == GroupFunction::Bound) {
        static constexpr std::array<std::string_view, 6> limits{"xmin", "xmax", "ymin",
                                                                "ymax", "zmin", "zmax"};
        bool ok = false;
        for (auto l : limits) ok = ok || arg.text == l;
        if (!ok)
          throw ExpressionError(fmt::format("invalid bound '{}' in bound(), expected xmin, "
                                            "xmax, ymin, ymax, zmin or zmax",
                                            arg.text),
                                arg.pos);
      } else if (arg.text != "x" && arg.text != "y" && arg.text != "z") {
        throw ExpressionError(
            fmt::format("invalid dimension '{}' in {}(), expected x, y or z", arg.text, fn.text),
            arg.pos);
      }
      n->arg = arg.text;
    }
    return n;
  }

  // reduce(max|min|avg|sum, G, FIELD).
  NodePtr parseReduce(const Token& fn) {
    std::vector<Word> words = readWords(fn);
    checkArity(fn, 3, words.size());
    auto n = std::make_unique<Node>();
    n->kind = NodeKind::Reduce;
    n->pos = fn.pos;
    const Word& op = words[0];
    if (op.text == "max") {
      n->reduceOp = ReduceOp::Max;
    } else if (op.text == "min") {
      n->reduceOp = ReduceOp::Min;
    } else if (op.text == "avg") {
      n->reduceOp = ReduceOp::Avg;
    } else if (op.text == "sum") {
      n->reduceOp = ReduceOp::Sum;
    } else {
      throw ExpressionError(fmt::format("invalid reduction '{}' in reduce(), expected max, min, "
                                        "avg or sum",
                                        op.text),
                            op.pos);
    }
    n->name = words[1].text;
    const Word& field = words[2];
    auto f = particleFieldFromName(field.text);
    if (!f || *f == ParticleField::Id || *f == ParticleField::Type)
      throw ExpressionError(fmt::format("invalid field '{}' in reduce(), expected x, y, z, vx, "
                                        "vy, vz, rho, p, e or mass",
                                        field.text),
                            field.pos);
    n->field = *f;
    return n;
  }
};

// Walks the tree. `perParticle` selects variableAt/particleField for particle `index`.
class Evaluator {
 public:
  Evaluator(ExpressionHost& host, bool perParticle, size_t index)
      : host_(host), perParticle_(perParticle), index_(index) {}

  double eval(const Node& n) const {
    switch (n.kind) {
      case NodeKind::Number:
        return n.value;
      case NodeKind::Negate:
        return -eval(*n.left);
      case NodeKind::Not:
        return eval(*n.left) == 0.0 ? 1.0 : 0.0;
      case NodeKind::Binary:
        return evalBinary(n);
      case NodeKind::Call:
        return evalCall(n);
      case NodeKind::Variable:
        return perParticle_ ? host_.variableAt(n.name, index_) : host_.variable(n.name);
      case NodeKind::Keyword: {
        std::optional<double> v = host_.keyword(n.name);
        if (!v)
          throw ExpressionError(fmt::format("unknown name '{}' in expression", n.name), n.pos);
        return *v;
      }
      case NodeKind::Field:
        if (!perParticle_)
          throw ExpressionError(fmt::format("particle field '{}' can only be used in an "
                                            "atom-style variable",
                                            particleFieldName(n.field)),
                                n.pos);
        return host_.particleField(n.field, index_);
      case NodeKind::Group:
        return host_.groupFunction(n.groupFn, n.name, n.arg);
      case NodeKind::Reduce:
        return host_.reduce(n.reduceOp, n.name, n.field);
    }
    return 0.0;
  }

 private:
  ExpressionHost& host_;
  bool perParticle_;
  size_t index_;

  // Throws when an operation turned finite operands into an infinite or NaN value.
  static double checked(double result, const Node& n, const std::string& what) {
    if (std::isfinite(result)) return result;
    if (std::isnan(result))
      throw ExpressionError(fmt::format("{} gives an undefined value (NaN)", what), n.pos);
    throw ExpressionError(fmt::format("{} gives an infinite value", what), n.pos);
  }

  double evalBinary(const Node& n) const {
    // && and || evaluate their right side only when needed.
    if (n.op == BinaryOp::And) return eval(*n.left) != 0.0 && eval(*n.right) != 0.0 ? 1.0 : 0.0;
    if (n.op == BinaryOp::Or) return eval(*n.left) != 0.0 || eval(*n.right) != 0.0 ? 1.0 : 0.0;
    double a = eval(*n.left);
    double b = eval(*n.right);
    double r = 0.0;
    switch (n.op) {
      case BinaryOp::Pow:
        r = std::pow(a, b);
        break;
      case BinaryOp::Mul:
        r = a * b;
        break;
      case BinaryOp::Div:
        if (b == 0.0) throw ExpressionError("division by zero", n.pos);
        r = a / b;
        break;
      case BinaryOp::Mod:
        if (b == 0.0) throw ExpressionError("modulo by zero", n.pos);
        r = std::fmod(a, b);
        break;
      case BinaryOp::Add:
        r = a + b;
        break;
      case BinaryOp::Sub:
        r = a - b;
        break;
      case BinaryOp::Lt:
        return a < b ? 1.0 : 0.0;
      case BinaryOp::Le:
        return a <= b ? 1.0 : 0.0;
      case BinaryOp::Gt:
        return a > b ? 1.0 : 0.0;
      case BinaryOp::Ge:
        return a >= b ? 1.0 : 0.0;
      case BinaryOp::Eq:
        return a == b ? 1.0 : 0.0;
      case BinaryOp::Ne:
        return a != b ? 1.0 : 0.0;
      case BinaryOp::And:
      case BinaryOp::Or:
        break;  // handled above
    }
    if (std::isfinite(r)) return r;
    return checked(r, n,
                   fmt::format("{} {} {}", formatNumber(a), binaryOpSymbol(n.op), formatNumber(b)));
  }

  double evalCall(const Node& n) const {
    double a = eval(*n.left);
    double b = n.right ? eval(*n.right) : 0.0;
    std::string_view name = mathFunctionName(n.fn);
    auto domainError = [&](std::string_view what) {
      throw ExpressionError(fmt::format("{} of {} ({})", name, what, formatNumber(a)), n.pos);
    };
    double r = 0.0;
    switch (n.fn) {
      case MathFunction::Sqrt:
        if (a < 0.0) domainError("a negative number");
        r = std::sqrt(a);
        break;
      case MathFunction::Exp:
        r = std::exp(a);
        break;
      case MathFunction::Ln:
        if (a <= 0.0) domainError("a non-positive number");
        r = std::log(a);
        break;
      case MathFunction::Log:
        if (a <= 0.0) domainError("a non-positive number");
        r = std::log10(a);
        break;
      case MathFunction::Abs:
        r = std::fabs(a);
        break;
      case MathFunction::Sin:
        r = std::sin(a);
        break;
      case MathFunction::Cos:
        r = std::cos(a);
        break;
      case MathFunction::Tan:
        r = std::tan(a);
        break;
      case MathFunction::Asin:
        if (a < -1.0 || a > 1.0) domainError("a number outside [-1, 1]");
        r = std::asin(a);
        break;
      case MathFunction::Acos:
        if (a < -1.0 || a > 1.0) domainError("a number outside [-1, 1]");
        r = std::acos(a);
        break;
      case MathFunction::Atan:
        r = std::atan(a);
        break;
      case MathFunction::Atan2:
        r = std::atan2(a, b);
        break;
      case MathFunction::Floor:
        r = std::floor(a);
        break;
      case MathFunction::Ceil:
        r = std::ceil(a);
        break;
      case MathFunction::Round:
        r = std::round(a);
        break;
      case MathFunction::Min:
        r = std::fmin(a, b);
        break;
      case MathFunction::Max:
        r = std::fmax(a, b);
        break;
    }
    if (std::isfinite(r)) return r;
    std::string call = n.right ? fmt::format("{}({}, {})", name, formatNumber(a), formatNumber(b))
                               : fmt::format("{}({})", name, formatNumber(a));
    return checked(r, n, call);
  }
};

}  // namespace

// Parses `text` once; the tree is shared by all copies of the result.
Expression Expression::parse(std::string_view text) {
  Parser parser(text);
  NodePtr root = parser.parseAll();
  Expression e;
  e.text_ = std::string(text);
  e.root_ = std::shared_ptr<const Node>(std::move(root));
  e.usesFields_ = parser.usesFields;
  e.firstFieldPosition_ = parser.firstFieldPos;
  e.firstFieldName_ = parser.firstFieldName;
  return e;
}

const std::string& Expression::text() const {
  return text_;
}

bool Expression::usesParticleFields() const {
  return usesFields_;
}

// A single value; an expression that mentions particle fields is refused up front, even
// when the field would not be reached (as in "0 && x").
double Expression::evaluate(ExpressionHost& host) const {
  if (!root_) throw ExpressionError("empty expression", 0);
  if (usesFields_)
    throw ExpressionError(fmt::format("particle field '{}' can only be used in an atom-style "
                                      "variable",
                                      firstFieldName_),
                          firstFieldPosition_);
  return Evaluator(host, false, 0).eval(*root_);
}

double Expression::evaluateAt(ExpressionHost& host, size_t i) const {
  if (!root_) throw ExpressionError("empty expression", 0);
  return Evaluator(host, true, i).eval(*root_);
}

}  // namespace sph

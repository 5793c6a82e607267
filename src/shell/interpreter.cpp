#include "shell/interpreter.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <iostream>

#include "app/session.h"
#include "core/communicator.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/path_policy.h"
#include "core/run_agreement.h"
#include "shell/args.h"
#include "shell/text_check.h"
#include "shell/words.h"
#include "state/config_journal.h"

namespace sph {

// One input source. Lines read so far are kept, so `jump SELF` can rewind even a pipe.
struct Interpreter::Source {
  std::string name;
  std::unique_ptr<std::istream> owned;
  std::istream* in = nullptr;  // null for the terminal (its lines are pushed in)
  std::vector<std::string> lines;
  size_t next = 0;                         // index of the next physical line to read
  size_t currentLine = 0;                  // 1-based line number of the logical line being executed
  std::optional<std::string> wantedLabel;  // skipping lines until `label L`

  std::optional<std::string> readPhysicalLine() {
    if (next < lines.size()) return lines[next++];
    std::string line;
    // On several MPI ranks rank 0 reads every input and hands each line to the others (only
    // it has the script's standard input), so that all run the same commands.
    bool read = world().root() && in && std::getline(*in, line);
    if (world().parallel()) {
      const std::string message = world().broadcast(read ? "1" + line : "0");
      read = message[0] == '1';
      line = message.substr(1);
    }
    if (!read) return std::nullopt;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
    return lines[next++];
  }
};

namespace {
// Renders "ERROR: message (where)" plus the line and a caret row under [column, column+width).
std::string formatError(const std::string& message, const std::string& where,
                        const std::string& line, long column, size_t width) {
  std::string out = "ERROR: " + message;
  if (!where.empty()) out += " (" + where + ")";
  if (!line.empty()) {
    // A multi-line (triple-quoted) line is shown on one row.
    std::string shown = line;
    for (char& c : shown) {
      if (c == '\n' || c == '\t') c = ' ';
    }
    out += "\n  " + shown;
    if (column >= 0) {
      out += "\n  " + std::string(static_cast<size_t>(column), ' ') +
             std::string(std::max<size_t>(width, 1), '^');
    }
  }
  return out;
}
}  // namespace

Interpreter::Interpreter(Session& session) : session_(session) {}
Interpreter::~Interpreter() = default;

std::unique_ptr<Interpreter::Source> Interpreter::openFile(const std::string& path,
                                                           const std::string& command) {
  if (const auto why = pathRefusal(path); why && command != "-in") {
    throw InputError(fmt::format("{}: cannot read '{}': {}", command, path, *why), 1);
  }
  // Only rank 0 reads input files (readPhysicalLine); it tells the others whether it could.
  std::unique_ptr<std::ifstream> file;
  std::string failure;
  if (world().root()) {
    file = std::make_unique<std::ifstream>(path);
    if (!*file) failure = std::strerror(errno);
  }
  failure = world().broadcast(failure);
  if (!failure.empty()) {
    throw InputError(fmt::format("{}: cannot open input file '{}': {}", command, path, failure), 1);
  }
  auto source = std::make_unique<Source>();
  source->name = path;
  source->in = file.get();
  source->owned = std::move(file);
  return source;
}

void Interpreter::runFile(const std::string& path) {
  std::unique_ptr<Source> source;
  try {
    source = openFile(path, "-in");
  } catch (const InputError& e) {
    throw LocatedError(formatError(e.what(), "", "", -1, 0));
  }
  sources_.push_back(std::move(source));
  runTop();
}

void Interpreter::runStream(std::istream& in, const std::string& name) {
  auto source = std::make_unique<Source>();
  source->name = name;
  source->in = &in;
  sources_.push_back(std::move(source));
  runTop();
}

void Interpreter::include(const std::string& path) {
  if (sources_.size() >= kMaxIncludeDepth) {
    throw InputError(fmt::format("include: more than {} nested input files (does '{}' include "
                                 "itself?)",
                                 kMaxIncludeDepth, path),
                     1);
  }
  sources_.push_back(openFile(path, "include"));
  runTop();
}

// Reads and executes the top source to its end, then pops it (also when it throws).
void Interpreter::runTop() {
  struct Pop {
    std::vector<std::unique_ptr<Source>>& sources;
    size_t depth;
    ~Pop() { sources.resize(depth - 1); }
  } pop{sources_, sources_.size()};
  Source& source = *sources_.back();
  while (auto logical = readLogicalLine(source)) {
    source.currentLine = logical->line;
    if (source.wantedLabel) {
      // Looking for the label: lines are split but neither substituted nor executed.
      std::vector<Word> words;
      try {
        words = splitWords(stripComment(logical->text));
      } catch (const InputError&) {
        continue;
      }
      if (words.size() >= 2 && words[0].text == "label" && words[1].text == *source.wantedLabel) {
        source.wantedLabel.reset();
      }
      continue;
    }
    // A signal while a script runs (installScriptInterruptHandlers) stops it here, between
    // commands; the run loop sees it between steps.
    if (interruptRequested && !session_.interactive) {
      throw LocatedError(
          formatError(fmt::format("interrupted ({}) before this line", interruptName()), location(),
                      "", -1, 0));
    }
    process(logical->text, location());
  }
  if (source.wantedLabel) {
    throw LocatedError(formatError(
        fmt::format("jump: label '{}' not found in '{}'", *source.wantedLabel, source.name), "", "",
        -1, 0));
  }
}

// Joins `&` continuations and lines inside an open `"""`.
std::optional<Interpreter::LogicalLine> Interpreter::readLogicalLine(Source& source) {
  std::optional<std::string> physical = source.readPhysicalLine();
  if (!physical) return std::nullopt;
  LogicalLine logical{*physical, source.next};
  while (true) {
    const bool tripleOpen = hasOpenTripleQuote(logical.text);
    if (!tripleOpen && continuesOnNextLine(logical.text)) {
      logical.text.erase(logical.text.find_last_of('&'));
    } else if (!tripleOpen) {
      break;
    }
    physical = source.readPhysicalLine();
    if (!physical) break;
    logical.text += tripleOpen ? "\n" : " ";
    logical.text += *physical;
  }
  return logical;
}

std::string Interpreter::location() const {
  if (sources_.empty()) return "";
  const Source& s = *sources_.back();
  if (!s.in) return "";  // the terminal: the line is right above the error
  return fmt::format("{}:{}", s.name, s.currentLine);
}

void Interpreter::echoLine(const std::string& raw) {
  if (echo_ == EchoMode::Screen || echo_ == EchoMode::Both) session_.log().toScreen(raw);
  if (echo_ == EchoMode::Log || echo_ == EchoMode::Both) session_.log().toLogFile(raw);
}

void Interpreter::executeLine(const std::string& line) {
  process(line, location());
}

void Interpreter::executeTerminalLine(const std::string& line) {
  if (sources_.empty()) {
    auto terminal = std::make_unique<Source>();
    terminal->name = "terminal";
    sources_.push_back(std::move(terminal));
  }
  Source& terminal = *sources_.front();
  terminal.lines.push_back(line);
  terminal.next = terminal.lines.size();
  terminal.currentLine = terminal.lines.size();
  process(line, "");
}

// Strips the comment, substitutes variables, splits into words and dispatches. Any error is
// turned into a LocatedError showing the line and a caret under the offending word.
void Interpreter::process(const std::string& raw, const std::string& where) {
  // Neither is shown: a line that is not text, or is megabytes long, would garble the error.
  if (raw.size() > kMaxLineLength) {
    throw LocatedError(formatError(
        fmt::format("input: expected a line of at most {} characters, got {} characters",
                    kMaxLineLength, raw.size()),
        where, "", -1, 0));
  }
  if (const auto at = firstNonTextByte(raw)) {
    throw LocatedError(
        formatError(fmt::format("input: expected text (UTF-8), got the byte 0x{:02x} at column {}",
                                static_cast<unsigned char>(raw[*at]), *at + 1),
                    where, "", -1, 0));
  }
  if (session_.limits.maxLines >= 0 && ++linesExecuted_ > session_.limits.maxLines) {
    throw LocatedError(formatError(fmt::format("input: more than {} lines executed (this "
                                               "session's limit)",
                                               session_.limits.maxLines),
                                   where, "", -1, 0));
  }
  echoLine(raw);
  const std::string uncommented = stripComment(raw);
  std::string line;
  std::vector<Word> words;
  try {
    line = session_.substitute(uncommented);
    words = splitWords(line);
  } catch (const InputError& e) {
    const bool atColumn = e.column() >= 0;
    throw LocatedError(
        formatError(e.what(), where, atColumn ? uncommented : line, atColumn ? e.column() : -1, 1));
  }
  if (words.empty()) return;
  std::vector<std::string> texts;
  for (const auto& w : words) texts.push_back(w.text);
  try {
    const Entry* entry = session_.registry().find(EntryKind::Command, texts[0]);
    if (!entry) {
      throw InputError(fmt::format("unknown command '{}'{}", texts[0],
                                   session_.registry().suggestion(EntryKind::Command, texts[0])),
                       0);
    }
    const RestartRole role = *entry->restart;
    const bool journaled = role == RestartRole::Replayed || role == RestartRole::Scene;
    std::vector<std::string> recorded = journaled ? texts : std::vector<std::string>{};
    entry->run(session_, Args(std::move(texts)));
    if (journaled && !session_.restoring()) session_.system().journal.record(recorded, role);
    // Only rank 0 writes, so only it can fail: every rank stops with it.
    agreeOnFailure(world(), [&] { session_.log().checkWrites(); });
  } catch (const InputError& e) {
    long column = -1;
    size_t width = 1;
    if (e.word() >= 0 && static_cast<size_t>(e.word()) < words.size()) {
      column = static_cast<long>(words[e.word()].column);
      width = words[e.word()].width;
    } else if (e.word() >= 0) {
      column = static_cast<long>(line.find_last_not_of(" \t") + 2);
    }
    throw LocatedError(formatError(e.what(), where, line, column, width));
  } catch (const RunError& e) {
    throw LocatedError(formatError(e.what(), where, "", -1, 0));
  } catch (const ExpressionError& e) {
    throw LocatedError(formatError(e.what(), where, line, -1, 0));
  } catch (const LocatedError&) {
    throw;
  } catch (const std::exception& e) {
    // A failure that is not the user's (out of memory, a bug): still one ERROR line.
    // words, not texts: texts was moved into the command's Args.
    throw LocatedError(
        formatError("internal error in " + words[0].text + ": " + e.what(), where, line, -1, 0));
  }
}

void Interpreter::jump(const std::string& file, const std::optional<std::string>& label) {
  if (skipNextJump_) {
    skipNextJump_ = false;
    return;
  }
  Source& source = *sources_.back();
  if (!source.in) {
    throw InputError("jump: not possible from the terminal; use include FILE to run a script", 0);
  }
  if (file == "SELF") {
    source.next = 0;
  } else {
    auto replacement = openFile(file, "jump");
    source.name = replacement->name;
    source.owned = std::move(replacement->owned);
    source.in = replacement->in;
    source.lines.clear();
    source.next = 0;
  }
  source.wantedLabel = label;
}

}  // namespace sph

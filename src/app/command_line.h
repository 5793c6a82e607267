#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shell/interpreter.h"

namespace sph {

// What the command line asked for.
struct CommandLine {
  std::optional<std::string> inputFile;                                // -in FILE
  std::vector<std::pair<std::string, std::vector<std::string>>> vars;  // -var NAME V...
  std::optional<EchoMode> echo;                                        // -echo MODE
  std::optional<std::string> logFile = std::string("log.sph");         // -log FILE|none
  bool screen = true;                                                  // -screen none
  bool interactive = false;                                            // -interactive
  bool safe = false;                                                   // -safe
  bool help = false;                                                   // -h, --help
  bool helpMarkdown = false;                                           // -h markdown
  bool version = false;                                                // --version
};

// Throws std::invalid_argument with a message naming the flag, what it expects and what it got.
CommandLine parseCommandLine(const std::vector<std::string>& args);

// The `-h` text: usage, the flags, and every registered command and style with its summary.
class Registry;
std::string usageText(const Registry& registry);

}  // namespace sph

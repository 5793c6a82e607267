#include "app/command_line.h"

#include <fmt/format.h>

#include <cctype>

#include "app/registry.h"
#include "core/variables.h"

namespace sph {

namespace {
// Every option is '-' and a letter (or "--"), so a negative number such as -1 or -.5 is a
// value (of -var), not an option.
bool isFlag(const std::string& word) {
  return word.size() > 1 && word[0] == '-' &&
         (std::isalpha(static_cast<unsigned char>(word[1])) || word[1] == '-');
}
}  // namespace

CommandLine parseCommandLine(const std::vector<std::string>& args) {
  CommandLine options;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    const auto value = [&](const char* what) -> const std::string& {
      if (i + 1 >= args.size()) {
        throw std::invalid_argument(fmt::format("{} expects {}, got nothing", flag, what));
      }
      return args[++i];
    };
    if (flag == "-in" || flag == "-i") {
      options.inputFile = value("an input file name");
    } else if (flag == "-var" || flag == "-v") {
      const std::string& name = value("a variable name and at least one value");
      if (!isVariableName(name)) {
        throw std::invalid_argument(
            fmt::format("{} expects a variable name (letters, digits, _), got '{}'", flag, name));
      }
      std::vector<std::string> values;
      while (i + 1 < args.size() && !isFlag(args[i + 1])) values.push_back(args[++i]);
      if (values.empty()) {
        throw std::invalid_argument(fmt::format("{} {} expects at least one value", flag, name));
      }
      options.vars.emplace_back(name, std::move(values));
    } else if (flag == "-echo" || flag == "-e") {
      const std::string& mode = value("none, screen, log or both");
      if (mode == "none")
        options.echo = EchoMode::None;
      else if (mode == "screen")
        options.echo = EchoMode::Screen;
      else if (mode == "log")
        options.echo = EchoMode::Log;
      else if (mode == "both")
        options.echo = EchoMode::Both;
      else
        throw std::invalid_argument(
            fmt::format("{} expects none, screen, log or both, got '{}'", flag, mode));
    } else if (flag == "-log" || flag == "-l") {
      const std::string& file = value("a log file name or none");
      options.logFile = file == "none" ? std::nullopt : std::optional<std::string>(file);
    } else if (flag == "-screen" || flag == "-sc") {
      const std::string& mode = value("none");
      if (mode != "none") {
        throw std::invalid_argument(fmt::format("{} expects none, got '{}'", flag, mode));
      }
      options.screen = false;
    } else if (flag == "-interactive") {
      options.interactive = true;
    } else if (flag == "-safe") {
      options.safe = true;
    } else if (flag == "-h" || flag == "-help" || flag == "--help") {
      options.help = true;
      // -h markdown: the command reference (share/doc/commands.md) instead of the listing.
      if (i + 1 < args.size() && args[i + 1] == "markdown") {
        options.helpMarkdown = true;
        ++i;
      }
    } else if (flag == "--version" || flag == "-version") {
      options.version = true;
    } else {
      throw std::invalid_argument(fmt::format(
          "unknown option '{}' (expected -in, -var, -echo, -log, -screen, -interactive, -safe, "
          "-h or --version)",
          flag));
    }
  }
  return options;
}

std::string usageText(const Registry& registry) {
  std::string out =
      "usage: sph [options] [< script]\n"
      "\n"
      "  -in FILE, -i FILE          read the script from FILE (default: stdin; a terminal\n"
      "                             gets the interactive shell)\n"
      "  -var NAME V..., -v NAME V  define an index variable before the script starts\n"
      "  -echo none|screen|log|both echo each command as it is read (default: log)\n"
      "  -log FILE|none, -l         log file (default: log.sph)\n"
      "  -screen none, -sc none     no output on the screen (errors still go to stderr)\n"
      "  -interactive               stay at the prompt after -in FILE\n"
      "  -safe                      refuse the shell command and files outside the working\n"
      "                             folder (absolute paths, ..)\n"
      "  -h, --help                 this text;  --version  the version\n"
      "  -h markdown                the whole command reference as Markdown\n"
      "\n"
      "`help NAME` inside sph explains any command or style below.\n";
  out += registryListing(registry);
  return out;
}

}  // namespace sph

// print "TEXT" [file F] [append F] [screen yes|no]
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "core/error.h"
#include "core/output_file.h"
#include "core/run_agreement.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
struct PrintParams {
  std::string text;
  std::string file;  // "" = none
  bool append = false;
  bool screen = true;
};

// Writes TEXT to the file under the output-file policy (io/output_file.h).
void writeText(const PrintParams& params);

bool isKeyword(const std::string& w) {
  return w == "file" || w == "append" || w == "screen";
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 1, -1, "\"TEXT\" [file F] [append F] [screen yes|no]");
  PrintParams params;
  // The text is every word up to the first keyword; quoted text was left alone by the reader,
  // so it is substituted now.
  size_t i = 1;
  std::string raw = args[i++];
  while (i < args.size() && !isKeyword(args[i])) raw += " " + args[i++];
  for (; i < args.size(); i += 2) {
    const size_t key = args.choice(i, {"file", "append", "screen"}, "file, append or screen");
    if (key == 2) {
      params.screen = args.choice(i + 1, {"yes", "no"}, "yes or no after screen") == 0;
    } else {
      params.file = args.word(i + 1, "a file name");
      params.append = key == 1;
    }
  }
  params.text = session.substitute(raw);

  // Rank 0 writes the file; a failure there is every rank's.
  agreeOnFailure(world(), [&] {
    if (!params.file.empty() && world().root()) writeText(params);
  });
  if (params.screen) session.log().toScreen(params.text);
  session.log().toLogFile(params.text);
}

void writeText(const PrintParams& params) {
  try {
    if (params.append) {
      appendOutputFile(params.file, params.text + "\n", false);
    } else {
      writeOutputFile(params.file, params.text + "\n");
    }
  } catch (const RunError& e) {
    throw InputError(fmt::format("print: {}", e.what()));
  }
}
}  // namespace

Entry printEntry() {
  return {EntryKind::Command,
          "print",
          "print a text after variable substitution",
          "print \"TEXT\" [file F] [append F] [screen yes|no]",
          R"help(Prints TEXT on the screen and in the log. ${NAME}, $N and $(EXPR[:FORMAT]) in TEXT
are substituted when print runs, also inside quotes, so a print inside a loop shows the
current values.

Keywords:
  file F       also write TEXT to file F (replacing it; missing folders are created)
  append F     also append TEXT to file F
  screen no    not on the screen (the log still gets it)

As LAMMPS's print, without universe (one sph run is one world).

Examples:
  print "step $(step): rho max = $(reduce(max,all,rho):%.6g)"
  print "${name} done" append results.txt screen no)help",
          run};
}

}  // namespace sph::commands

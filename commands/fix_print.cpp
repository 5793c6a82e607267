// fix ID GROUP print N "TEXT" [file F|append F] [screen yes|no] [title T]
#include "fixes/fix_print.h"

#include "commands/commands.h"
#include "commands/fix_support.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 2, -1, "N \"TEXT\" [file F|append F] [screen yes|no] [title T]");
  FixPrintParams params;
  params.every = args.positiveInteger(4, "N, a positive number of steps");
  params.text = args.word(5, "the TEXT to print");
  bool fileGiven = false;
  for (size_t i = 6; i < args.size(); i += 2) {
    const size_t key =
        args.choice(i, {"file", "append", "screen", "title"}, "file, append, screen or title");
    if (key <= 1) {
      if (fileGiven) args.fail(i, "one file or append at most");
      fileGiven = true;
      params.file = args.word(i + 1, "a file name");
      params.append = key == 1;
    } else if (key == 2) {
      params.screen = args.choice(i + 1, {"yes", "no"}, "yes or no after screen") == 0;
    } else {
      // Substituted now: the title is written when the fix is defined.
      params.title = session.substitute(args.word(i + 1, "a title line after title"));
    }
  }
  const FixTarget t = fixTarget(session, args);
  auto substitute = [&session](const std::string& text) { return session.substitute(text); };
  installFix(session, std::make_unique<FixPrint>(t.id, t.group, t.groupBit, std::move(params),
                                                 substitute, session.restoring()));
}
}  // namespace

Entry fixPrintEntry() {
  return {EntryKind::FixStyle,
          "print",
          "print a text every N steps (a time series)",
          "fix ID GROUP print N \"TEXT\" [file F|append F] [screen yes|no] [title T]",
          R"help(Every N steps (on the steps that are multiples of N, the first step of each run
included) prints TEXT with its variables substituted then: $NAME, ${NAME} and
$(EXPR[:FORMAT]), so quote TEXT with single quotes or triple quotes to keep the $ for later.
It goes to the screen and the log, and with file or append also to a file: a time series
of any expression without splitting the run. GROUP is not used.

Keywords:
  file F       write to F, created (missing folders too) when the fix is defined, starting
               with the title line
  append F     add to F instead
  screen no    not on the screen (the log still gets it)
  title T      the first line of the file (default "# Fix print output for fix ID")

As LAMMPS's fix print (same keywords and default title).

Example:
  variable T equal time*sqrt(2*9.81/0.05715)
  fix front all print 100 '$(v_T) $(bound(fluid,xmax))' file out/front.txt screen no)help",
          run};
}

}  // namespace sph::commands

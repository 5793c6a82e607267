#include "shell/interactive.h"

// clang-format off
#include <cstdio>
#include <readline/readline.h>
#include <readline/history.h>
// clang-format on

#include <unistd.h>

#include <cctype>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

#include "app/session.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "shell/completion.h"
#include "shell/interpreter.h"
#include "shell/words.h"

namespace sph {

namespace {
Session* gSession = nullptr;  // readline's callbacks are plain functions
volatile std::sig_atomic_t gInReadline = 0;
Completion gCompletion;

char* nextCandidate(const char* /*text*/, int state) {
  static size_t index = 0;
  if (state == 0) index = 0;
  if (index >= gCompletion.candidates.size()) return nullptr;
  return strdup(gCompletion.candidates[index++].c_str());
}

char** completeLine(const char* text, int start, int /*end*/) {
  const std::string before(rl_line_buffer, static_cast<size_t>(start));
  gCompletion = completeWord(*gSession, before, text);
  rl_completion_append_character = gCompletion.appendAfter;
  rl_attempted_completion_over = gCompletion.wantsFileName ? 0 : 1;
  if (gCompletion.candidates.empty()) return nullptr;
  return rl_completion_matches(text, nextCandidate);
}

// Where readline splits the line into words for completion. Expressions break at their
// operators (v_a/v_b), but a word of name characters keeps its '/': a style (fix
// sph/density/continuity) or a file path completes as one word.
char* completionWordBreaks() {
  static char operators[] = " \t\n\"'(){}*+-/^%,<>=!&|:";
  static char blanks[] = " \t\n\"'";
  int start = rl_point;
  while (start > 0 && !std::isspace(static_cast<unsigned char>(rl_line_buffer[start - 1]))) --start;
  for (int i = start; i < rl_point; ++i) {
    const unsigned char c = static_cast<unsigned char>(rl_line_buffer[i]);
    if (!std::isalnum(c) && c != '_' && c != '.' && c != '/') return operators;
  }
  return blanks;
}

// Ctrl-C at the prompt throws away what was typed and shows a fresh prompt; during a command
// it asks a run to stop after the current step.
void clearLineOnInterrupt(int) {
  if (!gInReadline) {
    interruptRequested = true;
    return;
  }
  rl_crlf();
  rl_replace_line("", 0);
  rl_on_new_line();
  rl_redisplay();
}

std::string historyPath() {
  if (const char* path = std::getenv("SPH_HISTORY")) return path;
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.sph_history";
}
}  // namespace

int runInteractiveShell(Session& session) {
  gSession = &session;
  session.interactive = true;
  rl_readline_name = "sph";
  rl_attempted_completion_function = completeLine;
  rl_completion_word_break_hook = completionWordBreaks;
  const std::string history = historyPath();
  if (read_history(history.c_str()) != 0) write_history(history.c_str());  // create it
  stifle_history(2000);
  std::signal(SIGINT, clearLineOnInterrupt);

  int status = 0;
  while (true) {
    gInReadline = 1;
    char* first = readline("sph> ");
    if (!first) {  // Ctrl-D
      std::fputc('\n', stdout);
      break;
    }
    std::string line = first;
    std::free(first);
    // Keep reading while the command continues (`&`) or a `"""` is open.
    while (true) {
      const bool tripleOpen = hasOpenTripleQuote(line);
      if (!tripleOpen && !continuesOnNextLine(line)) break;
      char* more = readline("...> ");
      if (!more) break;
      if (tripleOpen) {
        line += "\n";
      } else {
        line.erase(line.find_last_of('&'));
        line += " ";
      }
      line += more;
      std::free(more);
    }
    gInReadline = 0;
    if (line.find_first_not_of(" \t") != std::string::npos) {
      HIST_ENTRY* last =
          history_length > 0 ? history_get(history_base + history_length - 1) : nullptr;
      if (!last || line != last->line) {
        add_history(line.c_str());
        append_history(1, history.c_str());
        history_truncate_file(history.c_str(), 2000);
      }
    }
    interruptRequested = false;
    try {
      session.interpreter().executeTerminalLine(line);
    } catch (const LocatedError& e) {
      session.log().error(e.what());
    } catch (const QuitRequest& quit) {
      status = quit.status;
      break;
    }
    session.log().flush();
  }
  std::signal(SIGINT, SIG_DFL);
  gSession = nullptr;
  return status;
}

}  // namespace sph

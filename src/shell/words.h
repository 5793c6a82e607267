#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sph {

// One word of an input line after quote removal, with where it stood in the line so that an
// error can put a caret under it.
struct Word {
  std::string text;
  size_t column = 0;  // offset of the word's first character in the line
  size_t width = 0;   // characters it spans in the line, quotes included
};

// Removes a `#` comment that is not inside quotes.
std::string stripComment(std::string_view line);

// True when the last printable character is `&`: the command continues on the next line.
bool continuesOnNextLine(std::string_view line);

// True when the text has an unclosed `"""`: the reader must keep appending lines.
bool hasOpenTripleQuote(std::string_view text);

// Splits a line into words on white space; "...", '...' and """...""" group words and are
// removed. Throws InputError on an unterminated quote.
std::vector<Word> splitWords(std::string_view line);

// Calls `visit(i, quoted)` for every character offset i of `text`, telling whether it lies
// inside quotes (quote characters themselves count as quoted). Used by comment stripping and
// variable substitution so that both agree on what is quoted.
template <typename Visit>
void scanQuotes(std::string_view text, Visit&& visit) {
  char quote = 0;  // 0, '\'', '"' or 'T' for triple quotes
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote == 0) {
      if (text.compare(i, 3, "\"\"\"") == 0) {
        visit(i, true), visit(i + 1, true), visit(i + 2, true);
        quote = 'T', i += 2;
        continue;
      }
      if (c == '"' || c == '\'') {
        quote = c;
        visit(i, true);
        continue;
      }
      visit(i, false);
    } else if (quote == 'T') {
      if (text.compare(i, 3, "\"\"\"") == 0) {
        visit(i, true), visit(i + 1, true), visit(i + 2, true);
        quote = 0, i += 2;
        continue;
      }
      visit(i, true);
    } else {
      visit(i, true);
      if (c == quote) quote = 0;
    }
  }
}

}  // namespace sph

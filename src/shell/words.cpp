#include "shell/words.h"

#include <cctype>

#include "core/error.h"

namespace sph {

namespace {
bool isSpace(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}
}  // namespace

std::string stripComment(std::string_view line) {
  size_t end = line.size();
  bool found = false;
  scanQuotes(line, [&](size_t i, bool quoted) {
    if (!found && !quoted && line[i] == '#') end = i, found = true;
  });
  return std::string(line.substr(0, end));
}

bool continuesOnNextLine(std::string_view line) {
  size_t end = line.size();
  while (end > 0 && isSpace(line[end - 1])) --end;
  return end > 0 && line[end - 1] == '&';
}

bool hasOpenTripleQuote(std::string_view text) {
  bool open = false;
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 3, "\"\"\"") == 0 && (quote == 0 || quote == 'T')) {
      quote = quote == 0 ? 'T' : 0;
      i += 2;
    } else if (quote == 0 && (text[i] == '"' || text[i] == '\'')) {
      quote = text[i];
    } else if (quote == text[i]) {
      quote = 0;
    }
    open = quote == 'T';
  }
  return open;
}

std::vector<Word> splitWords(std::string_view line) {
  std::vector<Word> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    if (i >= line.size()) break;
    Word word;
    word.column = i;
    while (i < line.size() && !isSpace(line[i])) {
      if (line.compare(i, 3, "\"\"\"") == 0) {
        const size_t close = line.find("\"\"\"", i + 3);
        if (close == std::string_view::npos) {
          throw InputError("unterminated triple quote \"\"\" in line",
                           static_cast<int>(words.size()));
        }
        word.text.append(line.substr(i + 3, close - i - 3));
        i = close + 3;
      } else if (line[i] == '"' || line[i] == '\'') {
        const size_t close = line.find(line[i], i + 1);
        if (close == std::string_view::npos) {
          throw InputError(std::string("unterminated quote ") + line[i] + " in line",
                           static_cast<int>(words.size()));
        }
        word.text.append(line.substr(i + 1, close - i - 1));
        i = close + 1;
      } else {
        word.text.push_back(line[i++]);
      }
    }
    word.width = i - word.column;
    words.push_back(std::move(word));
  }
  return words;
}

}  // namespace sph

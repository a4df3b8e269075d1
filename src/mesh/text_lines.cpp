#include "zipit/mesh/detail/text_lines.hpp"

#include <cctype>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "zipit/mesh/error.hpp"

namespace zipit::detail {

void skip_byte_order_mark(std::istream& in, const std::string& what) {
  const std::streampos start = in.tellg();
  if (start == std::streampos(-1)) return; // not seekable: nothing can be put back
  unsigned char mark[3] = {};
  in.read(reinterpret_cast<char*>(mark), 3);
  const std::streamsize got = in.gcount();
  const bool utf8 = got == 3 && mark[0] == 0xEF && mark[1] == 0xBB && mark[2] == 0xBF;
  const bool utf16 = got >= 2 && ((mark[0] == 0xFF && mark[1] == 0xFE) || (mark[0] == 0xFE && mark[1] == 0xFF));
  if (utf16) { // FF FE is also how UTF-32 (little-endian) starts
    throw Error(what + " is UTF-16 or UTF-32 text (it starts with that byte-order mark); "
                       "save it as ASCII or UTF-8");
  }
  in.clear();
  if (!utf8) in.seekg(start);
}

TokenLines::TokenLines(std::istream& in, std::string source, char comment, bool join_continued)
    : in_(in), source_(std::move(source)), comment_(comment), join_continued_(join_continued) {}

bool TokenLines::next() {
  tokens_.clear();
  std::string line;
  while (tokens_.empty() && std::getline(in_, line)) {
    first_line_ = ++line_;
    // OBJ's continuation: "f 1 2 \" + "3" is one statement.
    while (join_continued_) {
      const std::size_t last = line.find_last_not_of(" \t\r");
      if (last == std::string::npos || line[last] != '\\') break;
      std::string more;
      line.erase(last);
      if (!std::getline(in_, more)) break;
      ++line_;
      line += ' ' + more;
    }
    if (comment_) line.erase(std::min(line.find(comment_), line.size()));
    std::istringstream words(line);
    for (std::string w; words >> w;) tokens_.push_back(std::move(w));
  }
  return !tokens_.empty();
}

std::string TokenLines::where() const { return source_ + ", line " + std::to_string(first_line_) + ": "; }

long long whole_number(const std::string& token, const std::string& where, const std::string& what) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != token.size()) {
    throw Error(where + "'" + shown_token(token) + "' is not a whole number (" + what + ")");
  }
  return v;
}

double real_number(const std::string& token, const std::string& where, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0') {
    throw Error(where + "'" + shown_token(token) + "' is not a number (" + what + ")");
  }
  return v;
}

std::string shown_token(const std::string& token, std::size_t limit) {
  std::string shown;
  for (char ch : token.substr(0, limit)) shown += std::isprint(static_cast<unsigned char>(ch)) ? ch : '?';
  return token.size() > limit ? shown + "..." : shown;
}

} // namespace zipit::detail

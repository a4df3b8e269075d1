#pragma once
// Reading text formats (OFF, OBJ, ASCII STL, labels) line by line as tokens, with the line
// number at hand for messages, and the number parsers their readers share.
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace zipit::detail {

/// Skips a UTF-8 byte-order mark at the stream's position (Windows editors write one; it carries
/// no content). Throws zipit::Error naming `what` for a UTF-16 or UTF-32 mark: zipit reads
/// ASCII / UTF-8 text only.
void skip_byte_order_mark(std::istream& in, const std::string& what);

/// The lines of a text file as tokens separated by any whitespace (spaces, tabs, CR), with
/// comments (from `comment` to the end of the line) removed. Blank lines are skipped.
class TokenLines {
public:
  /// `source` names the input in messages ("OFF file 'x.off'"); `comment` is 0 for none.
  /// A line ending in a backslash continues on the next one when `join_continued` (OBJ).
  TokenLines(std::istream& in, std::string source, char comment = '#', bool join_continued = false);

  /// Reads the next line that holds a token; false at the end of the input.
  bool next();
  const std::vector<std::string>& tokens() const { return tokens_; }
  /// The (first) line the current tokens came from, counted from 1.
  std::size_t line() const { return first_line_; }
  /// "SOURCE, line N: ", the start of a message about the current line.
  std::string where() const;
  const std::string& source() const { return source_; }

private:
  std::istream& in_;
  std::string source_;
  char comment_;
  bool join_continued_;
  std::size_t line_ = 0, first_line_ = 0;
  std::vector<std::string> tokens_;
};

/// `token` as a whole number (long long); otherwise throws zipit::Error
/// "<where>'<token>' is not a whole number (<what>)".
long long whole_number(const std::string& token, const std::string& where, const std::string& what);

/// `token` as a real number (strtod's syntax, so "nan" and "inf" pass: build_mesh() names
/// them); otherwise throws zipit::Error "<where>'<token>' is not a number (<what>)".
double real_number(const std::string& token, const std::string& where, const std::string& what);

/// `token` cut to `limit` characters with "..." and unprintable bytes shown as '?', for messages.
std::string shown_token(const std::string& token, std::size_t limit = 24);

} // namespace zipit::detail

// The parser: text to a Document of located Values. Loading files and reading Values
// live in json_reader.cpp.
#include "scene/json.h"

#include <charconv>
#include <cstdint>
#include <string>
#include <unordered_map>

namespace prisme::json {
namespace {

constexpr int kMaxDepth = 256;  // broken input must give an error, not a stack overflow

constexpr auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
constexpr auto isContinuation = [](char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
};
// Not "'" + s + "'": GCC 12 gives a false -Wrestrict for literal + std::string&&.
const auto quote = [](std::string_view s) { return std::string(1, '\'').append(s) + '\''; };
constexpr auto isWordChar = [](char c) {
  return isDigit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
};

std::string hex4(uint32_t v) {
  std::string s(4, '0');
  for (int i = 3; i >= 0; --i, v >>= 4) s[i] = "0123456789ABCDEF"[v & 0xF];
  return s;
}

void appendUtf8(std::string& out, uint32_t cp) {
  int n = cp < 0x80 ? 1 : cp < 0x800 ? 2 : cp < 0x10000 ? 3 : 4;
  constexpr unsigned lead[] = {0, 0, 0xC0, 0xE0, 0xF0};
  out += static_cast<char>(n == 1 ? cp : lead[n] | (cp >> (6 * (n - 1))));
  for (int i = n - 2; i >= 0; --i) out += static_cast<char>(0x80 | ((cp >> (6 * i)) & 0x3F));
}

// Why `s` (the whole run of number-like characters) is not an RFC 8259 number, or "".
std::string numberProblem(std::string_view s) {
  size_t i = 0;
  auto digits = [&] {
    size_t begin = i;
    while (i < s.size() && isDigit(s[i])) ++i;
    return i > begin;
  };
  if (s[i] == '-') ++i;
  if (i == s.size() || !isDigit(s[i])) return "expected a digit after '-'";
  if (s[i] == '0' && i + 1 < s.size() && isDigit(s[i + 1])) return "leading zeros are not allowed";
  digits();
  if (i < s.size() && s[i] == '.' && (++i, !digits())) return "expected a digit after '.'";
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    i += i + 1 < s.size() && (s[i + 1] == '+' || s[i + 1] == '-') ? 2 : 1;
    if (!digits()) return "expected a digit in the exponent";
  }
  return i < s.size() ? "unexpected " + quote(s.substr(i, 1)) : "";
}

}  // namespace

class Parser {
 public:
  explicit Parser(Document& doc) : doc_(doc), text_(doc.text_) {}

  void run() {
    if (text_.starts_with("\xEF\xBB\xBF")) cur_.pos = 3;  // invisible, so not a column
    skipSpace();
    parseValue(doc_.root_, 0);
    skipSpace();
    if (!atEnd()) fail(cur_, "expected end of input after the document, found " + found());
  }

 private:
  struct Cursor {
    size_t pos = 0;
    int line = 1;
    int column = 1;
  };

  bool atEnd() const { return cur_.pos >= text_.size(); }
  char peek(size_t k = 0) const { return cur_.pos + k < text_.size() ? text_[cur_.pos + k] : 0; }
  void advance() {
    char c = text_[cur_.pos++];
    cur_.line += c == '\n';
    // The column moves once per UTF-8 character: on its last byte.
    cur_.column = c == '\n' ? 1 : cur_.column + (atEnd() || !isContinuation(text_[cur_.pos]));
  }

  [[noreturn]] void fail(const Cursor& at, std::string_view message) const {
    throw Error(SourceLocation{doc_.fileName_, at.line, at.column}, message,
                lineOf(text_, at.line));
  }

  // The character under the cursor, for "found ..." in messages.
  std::string found() const {
    if (atEnd()) return "end of input";
    unsigned char c = static_cast<unsigned char>(peek());
    if (c < 0x20 || c == 0x7F) return "control character U+" + hex4(c);
    if (c == '\'') return "\"'\"";
    size_t n = 1;
    while (cur_.pos + n < text_.size() && isContinuation(text_[cur_.pos + n])) ++n;
    return quote(text_.substr(cur_.pos, n));
  }

  // At end of input the caret goes just after the last token, not onto a line that may be
  // empty or a comment, and the unclosed bracket `open` of the enclosing container is named.
  [[noreturn]] void expected(std::string_view what, const Cursor* open = nullptr) const {
    if (!atEnd()) fail(cur_, "expected " + std::string(what) + ", found " + found());
    std::string message = "unexpected end of input; expected " + std::string(what);
    if (open)
      message += std::string("; the ") + (text_[open->pos] == '{' ? "object" : "array") +
                 " opened at line " + std::to_string(open->line) + ", column " +
                 std::to_string(open->column) + " is never closed";
    fail(tokenEnd_, message);
  }

  void skipSpace() {
    tokenEnd_ = cur_;
    for (;;) {
      char c = peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        advance();
      } else if (c == '/' && peek(1) == '/') {
        while (!atEnd() && peek() != '\n') advance();
      } else if (c == '/' && peek(1) == '*') {
        size_t close = text_.find("*/", cur_.pos + 2);
        if (close == text_.npos) fail(cur_, "unterminated comment; missing '*/'");
        while (cur_.pos < close + 2) advance();
      } else {
        return;
      }
    }
  }

  void parseValue(Value& v, int depth) {
    v.doc_ = &doc_;
    v.line_ = cur_.line;
    v.column_ = cur_.column;
    if (depth > kMaxDepth) fail(cur_, "nesting deeper than 256 levels");
    char c = peek();
    if (atEnd()) expected("a value");
    if (c == '{' || c == '[') return parseContainer(v, depth);
    if (c == '-' || isDigit(c)) return parseNumber(v);
    if (c != '"') return parseWord(v);
    v.data_ = parseString();
  }

  void parseWord(Value& v) {
    Cursor start = cur_;
    while (isWordChar(peek())) advance();
    std::string_view word = text_.substr(start.pos, cur_.pos - start.pos);
    if (word.empty()) expected("a value");
    if (word == "NaN" || word == "Infinity")
      fail(start, quote(word) + " is not valid JSON; numbers must be finite");
    if (word != "null" && word != "true" && word != "false")
      fail(start, "expected a value, found " + quote(word));
    if (word != "null") v.data_ = word == "true";
  }

  void parseNumber(Value& v) {
    Cursor start = cur_;
    // Take the whole run of number-like characters so that "01" or "1.2.3" is reported as
    // one invalid number instead of a number followed by something unexpected.
    auto numberChar = [](char c) {
      return isDigit(c) || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
    };
    while (numberChar(peek())) advance();
    std::string_view token = text_.substr(start.pos, cur_.pos - start.pos);
    if (token == "-" && text_.substr(cur_.pos, 8) == "Infinity")
      fail(start, quote("-Infinity") + " is not valid JSON; numbers must be finite");
    std::string problem = numberProblem(token);
    if (!problem.empty()) fail(start, "invalid number '" + std::string(token) + "': " + problem);
    double& x = v.data_.emplace<double>();
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
    if (ec == std::errc::result_out_of_range) {
      // Underflow is harmless (the value is zero for every purpose); overflow is not.
      size_t e = token.find_first_of("eE");
      if (e == token.npos || token[e + 1] != '-')
        fail(start, "number '" + std::string(token) + "' is too large for a double");
      x = token[0] == '-' ? -0.0 : 0.0;
    }
  }

  uint32_t parseHex4(const Cursor& escape) {
    uint32_t value = 0;
    const char* p = text_.data() + cur_.pos;
    if (text_.size() - cur_.pos < 4 || std::from_chars(p, p + 4, value, 16).ptr != p + 4)
      fail(escape, "invalid unicode escape; expected 4 hex digits after '\\u'");
    for (int i = 0; i < 4; ++i) advance();
    return value;
  }

  void parseEscape(std::string& out, const Cursor& open) {
    Cursor escape = cur_;
    advance();
    char c = peek();
    if (atEnd() || c == '\n') fail(open, "unterminated string; missing closing '\"'");
    const char* simple = "\"\"\\\\//b\bf\fn\nr\rt\t";
    for (const char* p = simple; *p; p += 2)
      if (c == p[0]) return advance(), void(out += p[1]);
    if (c != 'u')
      fail(escape,
           "invalid escape: expected one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u after '\\', "
           "found " +
               found());
    advance();
    uint32_t cp = parseHex4(escape);
    if (cp >= 0xDC00 && cp <= 0xDFFF)
      fail(escape, "unpaired low surrogate \\u" + hex4(cp) + " in string");
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      uint32_t low = 0;
      if (peek() == '\\' && peek(1) == 'u') {
        Cursor second = cur_;
        advance(), advance();
        low = parseHex4(second);
      }
      if (low < 0xDC00 || low > 0xDFFF)
        fail(escape, "unpaired high surrogate \\u" + hex4(cp) +
                         "; it must be followed by a low surrogate \\uDC00-\\uDFFF");
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    }
    appendUtf8(out, cp);
  }

  std::string parseString() {
    Cursor open = cur_;
    advance();
    std::string out;
    for (;;) {
      char c = peek();
      // A raw newline inside a string almost always means the closing quote is missing.
      if (atEnd() || c == '\n') fail(open, "unterminated string; missing closing '\"'");
      if (c == '"') break;
      if (c == '\\') {
        parseEscape(out, open);
      } else if (static_cast<unsigned char>(c) < 0x20) {
        fail(cur_, found() + " in string; write it as an escape such as \\t or \\n");
      } else {
        out += c;
        advance();
      }
    }
    advance();
    return out;
  }

  // Arrays and objects share everything but how an element starts.
  void parseContainer(Value& v, int depth) {
    bool isObject = peek() == '{';
    char close = isObject ? '}' : ']';
    if (isObject)
      v.data_.emplace<std::vector<Member>>();
    else
      v.data_.emplace<std::vector<Value>>();
    Cursor open = cur_;
    advance();
    skipSpace();
    if (peek() == close) return advance();
    // Keys seen so far with the index of their member, for the duplicate check: a linear
    // search per key would make an object of 60,000 materials take minutes.
    std::unordered_map<std::string, size_t> keys;
    for (;;) {
      Value& element =
          isObject ? parseKey(v, open, keys) : std::get<std::vector<Value>>(v.data_).emplace_back();
      parseValue(element, depth + 1);
      skipSpace();
      if (peek() == close) return advance();
      if (peek() != ',') expected(isObject ? "',' or '}'" : "',' or ']'", &open);
      Cursor comma = cur_;
      advance();
      skipSpace();
      if (peek() == close)
        fail(comma, std::string("trailing comma in ") + (isObject ? "object" : "array") +
                        "; JSON allows no comma before '" + close + "'");
    }
  }

  // Parses `"key":` and returns the member's value, still to be filled.
  Value& parseKey(Value& object, const Cursor& open,
                  std::unordered_map<std::string, size_t>& keys) {
    if (peek() != '"') expected("a key in double quotes", &open);
    Cursor keyAt = cur_;
    Member member{parseString(), keyAt.line, keyAt.column, {}};
    auto& members = std::get<std::vector<Member>>(object.data_);
    if (auto [it, inserted] = keys.try_emplace(member.key, members.size()); !inserted) {
      const Member& first = members[it->second];
      fail(keyAt, "duplicate key '" + member.key + "'; first defined at line " +
                      std::to_string(first.keyLine) + ", column " +
                      std::to_string(first.keyColumn));
    }
    skipSpace();
    if (peek() != ':') expected("':' after key '" + member.key + "'");
    advance();
    skipSpace();
    return std::get<std::vector<Member>>(object.data_).emplace_back(std::move(member)).value;
  }

  Document& doc_;
  std::string_view text_;
  Cursor cur_;
  Cursor tokenEnd_;
};

std::unique_ptr<Document> Document::parse(std::string text, std::string fileName) {
  std::unique_ptr<Document> doc(new Document(std::move(text), std::move(fileName)));
  Parser(*doc).run();
  return doc;
}

}  // namespace prisme::json

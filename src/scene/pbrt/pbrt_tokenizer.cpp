#include "scene/pbrt/pbrt_tokenizer.h"

#include <charconv>
#include <cmath>

namespace prisme::pbrt {
namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool isDelimiter(char c) {
  return isSpace(c) || c == '"' || c == '[' || c == ']' || c == '#';
}

}  // namespace

Error Loc::error(std::string_view message) const {
  return Error(SourceLocation{file ? file->path : "<pbrt>", line, column}, message,
               file ? lineOf(file->text, line) : std::string_view{});
}

std::string Loc::where() const {
  return (file ? file->path : std::string("<pbrt>")) + ":" + std::to_string(line) + ":" +
         std::to_string(column);
}

std::string Loc::warning(std::string_view message) const {
  return where() + ": warning: " + std::string(message) +
         quotedLine(file ? lineOf(file->text, line) : std::string_view{}, column);
}

Tokenizer::Tokenizer(std::shared_ptr<const SourceFile> file)
    : file_(std::move(file)), text_(file_->text) {}

void Tokenizer::advance() {
  char c = text_[pos_++];
  line_ += c == '\n';
  // Columns count UTF-8 characters, as the JSON reader's do: a continuation byte is not one.
  bool continuation =
      pos_ < text_.size() && (static_cast<unsigned char>(text_[pos_]) & 0xC0) == 0x80;
  column_ = c == '\n' ? 1 : column_ + !continuation;
}

void Tokenizer::skipSpace() {
  while (pos_ < text_.size()) {
    if (isSpace(text_[pos_])) {
      advance();
    } else if (text_[pos_] == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') advance();
    } else {
      break;
    }
  }
}

const Token& Tokenizer::peek() {
  if (!peeked_) {
    lookahead_ = scan();
    peeked_ = true;
  }
  return lookahead_;
}

Token Tokenizer::next() {
  if (peeked_) {
    peeked_ = false;
    return std::move(lookahead_);
  }
  return scan();
}

Token Tokenizer::scan() {
  skipSpace();
  Token t;
  t.loc = here();
  if (pos_ >= text_.size()) return t;
  char c = text_[pos_];
  if (c == '[' || c == ']') {
    t.kind = c == '[' ? Token::Kind::Open : Token::Kind::Close;
    t.text = std::string(1, c);
    advance();
    return t;
  }
  if (c == '"') {
    t.kind = Token::Kind::String;
    advance();
    for (;;) {
      if (pos_ >= text_.size() || text_[pos_] == '\n')
        throw t.loc.error("unterminated string: no closing '\"' on this line");
      char d = text_[pos_];
      if (d == '"') break;
      if (d == '\\' && pos_ + 1 < text_.size() && text_[pos_ + 1] != '\n') {
        advance();
        char e = text_[pos_];
        t.text += e == 'n' ? '\n' : e == 't' ? '\t' : e;
      } else {
        t.text += d;
      }
      advance();
    }
    advance();
    return t;
  }
  size_t begin = pos_;
  while (pos_ < text_.size() && !isDelimiter(text_[pos_])) advance();
  t.text = text_.substr(begin, pos_ - begin);
  bool numeric = c == '-' || c == '+' || c == '.' || (c >= '0' && c <= '9');
  if (!numeric) {
    t.kind = Token::Kind::Word;
    return t;
  }
  t.kind = Token::Kind::Number;
  const char* first = t.text.data() + (c == '+');
  const char* last = t.text.data() + t.text.size();
  auto [end, ec] = std::from_chars(first, last, t.number);
  if (ec != std::errc() || end != last || !std::isfinite(t.number))
    throw t.loc.error("'" + t.text + "' is not a number");
  return t;
}

}  // namespace prisme::pbrt

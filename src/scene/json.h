#pragma once
// JSON for hand-written scene files. Every value remembers where it came from, so that a
// mistake noticed long after parsing (a wrong type, an unknown key, a value out of range)
// is still reported like a compiler error: file:line:column, the line and a caret.
//
// RFC 8259 is followed strictly, with one extension: `//` line comments and `/* */` block
// comments are accepted wherever whitespace is, because scene files are written by hand.
// Duplicate keys are errors: in a scene file the second one is always a mistake.
// Columns count UTF-8 characters (not bytes) from 1; a tab is one column.
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/error.h"

namespace prisme::json {

enum class Type { Null, Bool, Number, String, Array, Object };

// The noun phrase for a type in "expected X, found Y": "a number", "an object", "null".
std::string_view describe(Type type);

class Document;
struct Member;

class Value {
 public:
  Value() = default;

  Type type() const { return static_cast<Type>(data_.index()); }
  bool isNull() const { return type() == Type::Null; }
  bool isBool() const { return type() == Type::Bool; }
  bool isNumber() const { return type() == Type::Number; }
  bool isString() const { return type() == Type::String; }
  bool isArray() const { return type() == Type::Array; }
  bool isObject() const { return type() == Type::Object; }

  // Position of the value's first character; 0 for a value not produced by the parser.
  int line() const { return line_; }
  int column() const { return column_; }
  const Document* doc() const { return doc_; }
  // file:line:column of the value, for descriptions that report problems after parsing.
  SourceLocation location() const;

  // Each accessor throws a located Error naming the expected and the actual type.
  bool asBool() const;
  double asNumber() const;
  const std::string& asString() const;
  const std::vector<Value>& items() const;
  const std::vector<Member>& members() const;  // in file order

  // nullptr when the key is absent or this is not an object.
  const Value* find(std::string_view key) const;
  const Member* findMember(std::string_view key) const;
  // Elements of an array or members of an object; 0 for scalars.
  size_t size() const;
  // Throws a located Error when this is not an array or the index is out of range.
  const Value& operator[](size_t index) const;

  // An Error at this value (or at the key of member `key`, falling back to this value
  // when there is no such member), with the source line and a caret.
  Error error(std::string_view message) const;
  Error keyError(std::string_view key, std::string_view message) const;

 private:
  friend class Parser;
  Error errorAt(int line, int column, std::string_view message) const;
  void require(Type type) const;

  // Alternatives in the order of Type; a variant keeps big arrays of numbers compact.
  std::variant<std::monostate, bool, double, std::string, std::vector<Value>, std::vector<Member>>
      data_;
  int line_ = 0;
  int column_ = 0;
  const Document* doc_ = nullptr;
};

struct Member {
  std::string key;
  int keyLine = 0;  // position of the key's opening quote
  int keyColumn = 0;
  Value value;
};

// Owns the text so that errors can quote the offending line, and pins the Values in place
// (neither copyable nor movable) so that their back pointers stay valid.
class Document {
 public:
  // Throws a located Error for malformed input. `fileName` is used verbatim in messages.
  static std::unique_ptr<Document> parse(std::string text, std::string fileName = "<string>");
  // Throws an Error naming `path` when the file cannot be read.
  static std::unique_ptr<Document> load(const std::string& path);

  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  const std::string& fileName() const { return fileName_; }
  const std::string& text() const { return text_; }
  const Value& root() const { return root_; }

 private:
  friend class Parser;
  Document(std::string text, std::string fileName)
      : fileName_(std::move(fileName)), text_(std::move(text)) {}

  std::string fileName_;
  std::string text_;
  Value root_;
};

}  // namespace prisme::json

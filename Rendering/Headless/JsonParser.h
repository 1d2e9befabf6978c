/**
 * A strict JSON parser (RFC 8259; no comments or trailing commas) for ParaView preset files:
 * JSON values only as much as presets need, and the line and column of the first error.
 */
#ifndef ProxyImages_JsonParser_h
#define ProxyImages_JsonParser_h

#include <string>
#include <utility>
#include <vector>

namespace proxyimages
{
namespace headless
{
/// A JSON value, only as much as presets need.
struct Json
{
  enum Kind
  {
    Null,
    Bool,
    Number,
    String,
    Array,
    Object
  } Type = Null;
  bool B = false;
  double N = 0.0;
  std::string S;
  std::vector<Json> Items;
  std::vector<std::pair<std::string, Json>> Members;

  /// The member named `key` of an object, or null.
  const Json* Find(const std::string& key) const;
};

class JsonParser
{
public:
  explicit JsonParser(const std::string& t)
    : Text(t)
  {
  }

  /// Parses the whole text into `out`. False with "line L column C: what" in `error`.
  bool Parse(Json& out, std::string& error);

private:
  std::string Where() const;
  bool Fail(const std::string& e);
  bool AtEnd() const { return this->Pos >= this->Text.size(); }
  /// Whether the next character is `c`.
  bool At(char c) const { return !this->AtEnd() && this->Text[this->Pos] == c; }
  /// Steps over `c` when it comes next.
  bool Skip(char c);
  void Space();
  bool Literal(const char* word);
  bool Value(Json& v, int depth);
  bool ObjectValue(Json& v, int depth);
  bool Member(std::pair<std::string, Json>& m, int depth);
  bool ArrayValue(Json& v, int depth);
  bool StringValue(std::string& s);
  bool Escape(std::string& s);
  bool UnicodeEscape(std::string& s);
  bool Digits();
  bool NumberValue(Json& v);

  const std::string& Text;
  size_t Pos = 0;
  std::string Error;
};
} // namespace headless
} // namespace proxyimages

#endif

#include "JsonParser.h"

#include <cmath>
#include <cstring>
#include <locale>
#include <sstream>

namespace proxyimages
{
namespace headless
{
const Json* Json::Find(const std::string& key) const
{
  for (const auto& m : this->Members)
  {
    if (m.first == key)
    {
      return &m.second;
    }
  }
  return nullptr;
}

bool JsonParser::Parse(Json& out, std::string& error)
{
  this->Space();
  if (!this->Value(out, 0))
  {
    error = this->Where() + this->Error;
    return false;
  }
  this->Space();
  if (this->Pos != this->Text.size())
  {
    error = this->Where() + "unexpected text after the JSON value";
    return false;
  }
  return true;
}

std::string JsonParser::Where() const
{
  int line = 1, col = 1;
  for (size_t i = 0; i < this->Pos && i < this->Text.size(); ++i)
  {
    if (this->Text[i] == '\n')
    {
      ++line;
      col = 1;
    }
    else
    {
      ++col;
    }
  }
  return "line " + std::to_string(line) + " column " + std::to_string(col) + ": ";
}

bool JsonParser::Fail(const std::string& e)
{
  this->Error = e;
  return false;
}

bool JsonParser::Skip(char c)
{
  if (!this->At(c))
  {
    return false;
  }
  ++this->Pos;
  return true;
}

void JsonParser::Space()
{
  while (!this->AtEnd() && std::strchr(" \t\r\n", this->Text[this->Pos]) != nullptr)
  {
    ++this->Pos;
  }
}

bool JsonParser::Literal(const char* word)
{
  const size_t n = std::strlen(word);
  if (this->Text.compare(this->Pos, n, word) == 0)
  {
    this->Pos += n;
    return true;
  }
  return false;
}

bool JsonParser::Value(Json& v, int depth)
{
  if (depth > 64)
  {
    return this->Fail("nested too deeply");
  }
  if (this->AtEnd())
  {
    return this->Fail("unexpected end of the file");
  }
  const char c = this->Text[this->Pos];
  if (c == '{')
  {
    return this->ObjectValue(v, depth);
  }
  if (c == '[')
  {
    return this->ArrayValue(v, depth);
  }
  if (c == '"')
  {
    v.Type = Json::String;
    return this->StringValue(v.S);
  }
  if (c == '-' || (c >= '0' && c <= '9'))
  {
    return this->NumberValue(v);
  }
  if (this->Literal("true") || this->Literal("false"))
  {
    v.Type = Json::Bool;
    v.B = c == 't';
    return true;
  }
  if (this->Literal("null"))
  {
    v.Type = Json::Null;
    return true;
  }
  return this->Fail(std::string("unexpected character '") + c + "'");
}

bool JsonParser::ObjectValue(Json& v, int depth)
{
  v.Type = Json::Object;
  ++this->Pos;
  this->Space();
  if (this->Skip('}'))
  {
    return true;
  }
  for (;;)
  {
    std::pair<std::string, Json> m;
    if (!this->Member(m, depth))
    {
      return false;
    }
    v.Members.push_back(std::move(m));
    this->Space();
    if (this->Skip(','))
    {
      continue;
    }
    if (this->Skip('}'))
    {
      return true;
    }
    return this->Fail("expected ',' or '}' in an object");
  }
}

bool JsonParser::Member(std::pair<std::string, Json>& m, int depth)
{
  this->Space();
  if (!this->At('"'))
  {
    return this->Fail("expected a member name in quotes");
  }
  if (!this->StringValue(m.first))
  {
    return false;
  }
  this->Space();
  if (!this->Skip(':'))
  {
    return this->Fail("expected ':' after a member name");
  }
  this->Space();
  return this->Value(m.second, depth + 1);
}

bool JsonParser::ArrayValue(Json& v, int depth)
{
  v.Type = Json::Array;
  ++this->Pos;
  this->Space();
  if (this->Skip(']'))
  {
    return true;
  }
  for (;;)
  {
    this->Space();
    Json item;
    if (!this->Value(item, depth + 1))
    {
      return false;
    }
    v.Items.push_back(std::move(item));
    this->Space();
    if (this->Skip(','))
    {
      continue;
    }
    if (this->Skip(']'))
    {
      return true;
    }
    return this->Fail("expected ',' or ']' in a list");
  }
}

bool JsonParser::StringValue(std::string& s)
{
  ++this->Pos; // opening quote
  while (!this->AtEnd())
  {
    const char c = this->Text[this->Pos++];
    if (c == '"')
    {
      return true;
    }
    if (static_cast<unsigned char>(c) < 0x20)
    {
      return this->Fail("control character in a string");
    }
    if (c != '\\')
    {
      s += c;
      continue;
    }
    if (this->AtEnd())
    {
      break;
    }
    if (!this->Escape(s))
    {
      return false;
    }
  }
  return this->Fail("unterminated string");
}

// The character after a backslash.
bool JsonParser::Escape(std::string& s)
{
  const char e = this->Text[this->Pos++];
  switch (e)
  {
    case '"': s += '"'; break;
    case '\\': s += '\\'; break;
    case '/': s += '/'; break;
    case 'b': s += '\b'; break;
    case 'f': s += '\f'; break;
    case 'n': s += '\n'; break;
    case 'r': s += '\r'; break;
    case 't': s += '\t'; break;
    case 'u': return this->UnicodeEscape(s);
    default: return this->Fail(std::string("bad escape '\\") + e + "'");
  }
  return true;
}

// The four hex digits after \u.
bool JsonParser::UnicodeEscape(std::string& s)
{
  if (this->Pos + 4 > this->Text.size())
  {
    return this->Fail("short \\u escape");
  }
  unsigned code = 0;
  for (int k = 0; k < 4; ++k)
  {
    const char h = this->Text[this->Pos++];
    code <<= 4;
    if (h >= '0' && h <= '9')
      code |= unsigned(h - '0');
    else if (h >= 'a' && h <= 'f')
      code |= unsigned(h - 'a' + 10);
    else if (h >= 'A' && h <= 'F')
      code |= unsigned(h - 'A' + 10);
    else
      return this->Fail("bad \\u escape");
  }
  // Names only: keep the code point as UTF-8 (surrogates kept as they are).
  if (code < 0x80)
  {
    s += static_cast<char>(code);
  }
  else if (code < 0x800)
  {
    s += static_cast<char>(0xC0 | (code >> 6));
    s += static_cast<char>(0x80 | (code & 0x3F));
  }
  else
  {
    s += static_cast<char>(0xE0 | (code >> 12));
    s += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (code & 0x3F));
  }
  return true;
}

// Steps over [0-9]*; true when there was at least one digit.
bool JsonParser::Digits()
{
  const size_t s = this->Pos;
  while (!this->AtEnd() && this->Text[this->Pos] >= '0' && this->Text[this->Pos] <= '9')
  {
    ++this->Pos;
  }
  return this->Pos > s;
}

bool JsonParser::NumberValue(Json& v)
{
  // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  const size_t start = this->Pos;
  this->Skip('-');
  if (!this->Skip('0') && !this->Digits())
  {
    return this->Fail("bad number");
  }
  if (this->Skip('.') && !this->Digits())
  {
    return this->Fail("bad number (no digit after '.')");
  }
  if (this->Skip('e') || this->Skip('E'))
  {
    if (!this->Skip('+'))
    {
      this->Skip('-');
    }
    if (!this->Digits())
    {
      return this->Fail("bad number (no exponent digits)");
    }
  }
  v.Type = Json::Number;
  std::istringstream in(this->Text.substr(start, this->Pos - start));
  in.imbue(std::locale::classic());
  in >> v.N;
  if (!std::isfinite(v.N))
  {
    return this->Fail("number out of range");
  }
  return true;
}
} // namespace headless
} // namespace proxyimages

#include "OpacityMap.h"

#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>

namespace proxyimages
{
namespace headless
{
namespace
{
// A JSON value, only as much as presets need.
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

  const Json* Find(const std::string& key) const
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
};

class Parser
{
public:
  explicit Parser(const std::string& t)
    : Text(t)
  {
  }

  bool Parse(Json& out, std::string& error)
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

private:
  std::string Where() const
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

  bool Fail(const std::string& e)
  {
    this->Error = e;
    return false;
  }

  void Space()
  {
    while (this->Pos < this->Text.size() &&
      std::strchr(" \t\r\n", this->Text[this->Pos]) != nullptr)
    {
      ++this->Pos;
    }
  }

  bool Literal(const char* word)
  {
    const size_t n = std::strlen(word);
    if (this->Text.compare(this->Pos, n, word) == 0)
    {
      this->Pos += n;
      return true;
    }
    return false;
  }

  bool Value(Json& v, int depth)
  {
    if (depth > 64)
    {
      return this->Fail("nested too deeply");
    }
    if (this->Pos >= this->Text.size())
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

  bool ObjectValue(Json& v, int depth)
  {
    v.Type = Json::Object;
    ++this->Pos;
    this->Space();
    if (this->Pos < this->Text.size() && this->Text[this->Pos] == '}')
    {
      ++this->Pos;
      return true;
    }
    for (;;)
    {
      this->Space();
      if (this->Pos >= this->Text.size() || this->Text[this->Pos] != '"')
      {
        return this->Fail("expected a member name in quotes");
      }
      std::pair<std::string, Json> m;
      if (!this->StringValue(m.first))
      {
        return false;
      }
      this->Space();
      if (this->Pos >= this->Text.size() || this->Text[this->Pos] != ':')
      {
        return this->Fail("expected ':' after a member name");
      }
      ++this->Pos;
      this->Space();
      if (!this->Value(m.second, depth + 1))
      {
        return false;
      }
      v.Members.push_back(std::move(m));
      this->Space();
      if (this->Pos < this->Text.size() && this->Text[this->Pos] == ',')
      {
        ++this->Pos;
        continue;
      }
      if (this->Pos < this->Text.size() && this->Text[this->Pos] == '}')
      {
        ++this->Pos;
        return true;
      }
      return this->Fail("expected ',' or '}' in an object");
    }
  }

  bool ArrayValue(Json& v, int depth)
  {
    v.Type = Json::Array;
    ++this->Pos;
    this->Space();
    if (this->Pos < this->Text.size() && this->Text[this->Pos] == ']')
    {
      ++this->Pos;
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
      if (this->Pos < this->Text.size() && this->Text[this->Pos] == ',')
      {
        ++this->Pos;
        continue;
      }
      if (this->Pos < this->Text.size() && this->Text[this->Pos] == ']')
      {
        ++this->Pos;
        return true;
      }
      return this->Fail("expected ',' or ']' in a list");
    }
  }

  bool StringValue(std::string& s)
  {
    ++this->Pos; // opening quote
    while (this->Pos < this->Text.size())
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
      if (this->Pos >= this->Text.size())
      {
        break;
      }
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
        case 'u':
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
          break;
        }
        default: return this->Fail(std::string("bad escape '\\") + e + "'");
      }
    }
    return this->Fail("unterminated string");
  }

  bool NumberValue(Json& v)
  {
    // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    const size_t start = this->Pos;
    auto digits = [&]() {
      const size_t s = this->Pos;
      while (this->Pos < this->Text.size() && this->Text[this->Pos] >= '0' &&
        this->Text[this->Pos] <= '9')
      {
        ++this->Pos;
      }
      return this->Pos > s;
    };
    if (this->Text[this->Pos] == '-')
    {
      ++this->Pos;
    }
    if (this->Pos < this->Text.size() && this->Text[this->Pos] == '0')
    {
      ++this->Pos;
    }
    else if (!digits())
    {
      return this->Fail("bad number");
    }
    if (this->Pos < this->Text.size() && this->Text[this->Pos] == '.')
    {
      ++this->Pos;
      if (!digits())
      {
        return this->Fail("bad number (no digit after '.')");
      }
    }
    if (this->Pos < this->Text.size() && (this->Text[this->Pos] == 'e' || this->Text[this->Pos] == 'E'))
    {
      ++this->Pos;
      if (this->Pos < this->Text.size() && (this->Text[this->Pos] == '+' || this->Text[this->Pos] == '-'))
      {
        ++this->Pos;
      }
      if (!digits())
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

  const std::string& Text;
  size_t Pos = 0;
  std::string Error;
};
} // namespace

bool CheckJson(const std::string& text, std::string& error)
{
  Json j;
  return Parser(text).Parse(j, error);
}

bool ReadPresetOpacity(const std::string& path, const std::string& name,
  std::vector<double>& points, std::string& presetName, std::string& error)
{
  points.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open the opacity map " + path;
    return false;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Json root;
  std::string why;
  if (!Parser(text).Parse(root, why))
  {
    error = path + " is not valid JSON (" + why + ")";
    return false;
  }
  std::vector<const Json*> presets;
  if (root.Type == Json::Array)
  {
    for (const Json& item : root.Items)
    {
      presets.push_back(&item);
    }
  }
  else if (root.Type == Json::Object)
  {
    presets.push_back(&root); // one preset, not in a list
  }
  else
  {
    error = path + " is not a ParaView preset file (expected a list of presets)";
    return false;
  }
  const Json* chosen = nullptr;
  std::string available;
  for (const Json* p : presets)
  {
    if (p->Type != Json::Object)
    {
      error = path + ": a preset is not a JSON object";
      return false;
    }
    const Json* n = p->Find("Name");
    const std::string pname = n && n->Type == Json::String ? n->S : std::string();
    available += (available.empty() ? "" : ", ") + ("'" + pname + "'");
    const Json* pts = p->Find("Points");
    if (name.empty() ? (pts != nullptr) : (pname == name))
    {
      chosen = p;
      presetName = pname;
      break;
    }
  }
  if (!chosen)
  {
    error = name.empty() ? path + " has no preset with opacity \"Points\""
                         : path + " has no preset named '" + name + "' (it has " +
        (available.empty() ? std::string("none") : available) + ")";
    return false;
  }
  const Json* pts = chosen->Find("Points");
  if (!pts || pts->Type != Json::Array)
  {
    error = "preset '" + presetName + "' in " + path + " has no opacity \"Points\" list";
    return false;
  }
  if (pts->Items.empty() || pts->Items.size() % 4 != 0)
  {
    error = "preset '" + presetName + "': \"Points\" must hold x, y, midpoint, sharpness "
                                      "quadruples (it has " +
      std::to_string(pts->Items.size()) + " values)";
    return false;
  }
  for (size_t i = 0; i < pts->Items.size(); ++i)
  {
    if (pts->Items[i].Type != Json::Number)
    {
      error = "preset '" + presetName + "': \"Points\" value " + std::to_string(i) +
        " is not a number";
      return false;
    }
    const double x = pts->Items[i].N;
    if (i % 4 != 0 && (x < 0.0 || x > 1.0))
    {
      error = "preset '" + presetName + "': opacity, midpoint and sharpness must lie in [0, 1] (\"Points\" value " +
        std::to_string(i) + " is " + std::to_string(x) + ")";
      return false;
    }
    points.push_back(x);
  }
  return true;
}

std::vector<float> SampleOpacity(
  const std::vector<double>& points, double x0, double x1, int n, bool rescale)
{
  vtkNew<vtkPiecewiseFunction> f;
  double lo = points.empty() ? 0.0 : points[0], hi = lo;
  for (size_t i = 0; i + 3 < points.size(); i += 4)
  {
    lo = std::min(lo, points[i]);
    hi = std::max(hi, points[i]);
  }
  for (size_t i = 0; i + 3 < points.size(); i += 4)
  {
    double x = points[i];
    if (rescale && hi > lo)
    {
      x = x0 + (x - lo) / (hi - lo) * (x1 - x0);
    }
    f->AddPoint(x, points[i + 1], points[i + 2], points[i + 3]);
  }
  std::vector<float> table(static_cast<size_t>(std::max(n, 0)), 0.0f);
  if (n > 0)
  {
    f->GetTable(x0, x1, n, table.data());
  }
  return table;
}

double TableKey(const std::vector<float>& table)
{
  // FNV-1a of the values, kept within a double's exact integers.
  std::uint64_t h = 1469598103934665603ull;
  for (float v : table)
  {
    unsigned char b[sizeof(float)];
    std::memcpy(b, &v, sizeof b);
    for (unsigned char c : b)
    {
      h = (h ^ c) * 1099511628211ull;
    }
  }
  return static_cast<double>(h >> 12);
}
} // namespace headless
} // namespace proxyimages

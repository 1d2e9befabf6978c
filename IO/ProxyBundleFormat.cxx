#include "ProxyBundleFormat.h"

#include "ProxyContract.h"

#include "vtkAbstractArray.h"
#include "vtkBitArray.h"
#include "vtkCharArray.h"
#include "vtkIdTypeArray.h"
#include "vtkLongArray.h"
#include "vtkLongLongArray.h"
#include "vtkShortArray.h"
#include "vtkSignedCharArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedLongArray.h"
#include "vtkUnsignedLongLongArray.h"
#include "vtkUnsignedShortArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <ImfDoubleAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFloatVectorAttribute.h>
#include <ImfIntAttribute.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>
#include <ImfVecAttribute.h>
#include <ImfXdr.h>

#include <Iex.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>

using proxyimages::bundle::DoubleList;
using proxyimages::bundle::IntList;

//------------------------------------------------------------------------------------------------
// The two attribute types. Values are read one at a time, so a corrupt size never makes the
// reader allocate more than the stream actually holds.
OPENEXR_IMF_INTERNAL_NAMESPACE_SOURCE_ENTER
template <>
const char* TypedAttribute<DoubleList>::staticTypeName()
{
  return "pxiDoubleVector";
}
template <>
void TypedAttribute<DoubleList>::writeValueTo(OStream& os, int) const
{
  for (double v : _value.Values)
  {
    Xdr::write<StreamIO>(os, v);
  }
}
template <>
void TypedAttribute<DoubleList>::readValueFrom(IStream& is, int size, int)
{
  if (size < 0 || size % 8 != 0)
  {
    throw IEX_NAMESPACE::InputExc("pxiDoubleVector attribute size is not a multiple of 8");
  }
  _value.Values.clear();
  for (int i = 0; i < size / 8; ++i)
  {
    double v;
    Xdr::read<StreamIO>(is, v);
    _value.Values.push_back(v);
  }
}
template <>
const char* TypedAttribute<IntList>::staticTypeName()
{
  return "pxiIntVector";
}
template <>
void TypedAttribute<IntList>::writeValueTo(OStream& os, int) const
{
  for (int v : _value.Values)
  {
    Xdr::write<StreamIO>(os, v);
  }
}
template <>
void TypedAttribute<IntList>::readValueFrom(IStream& is, int size, int)
{
  if (size < 0 || size % 4 != 0)
  {
    throw IEX_NAMESPACE::InputExc("pxiIntVector attribute size is not a multiple of 4");
  }
  _value.Values.clear();
  for (int i = 0; i < size / 4; ++i)
  {
    int v;
    Xdr::read<StreamIO>(is, v);
    _value.Values.push_back(v);
  }
}
OPENEXR_IMF_INTERNAL_NAMESPACE_SOURCE_EXIT

namespace proxyimages
{
namespace bundle
{
using DoubleListAttribute = Imf::TypedAttribute<DoubleList>;
using IntListAttribute = Imf::TypedAttribute<IntList>;

void RegisterAttributeTypes()
{
  static std::once_flag once;
  std::call_once(once, [] {
    if (!Imf::Attribute::knownType(DoubleListAttribute::staticTypeName()))
    {
      DoubleListAttribute::registerAttributeType();
    }
    if (!Imf::Attribute::knownType(IntListAttribute::staticTypeName()))
    {
      IntListAttribute::registerAttributeType();
    }
  });
}

//------------------------------------------------------------------------------------------------
std::string PartName(const std::string& arrayName)
{
  namespace arrays = contract::arrays;
  static const char* known[] = { arrays::Depth, arrays::Distortion, arrays::Attenuation,
    arrays::Opacity, arrays::Reference, arrays::SegmentColor, arrays::SegmentDepth,
    arrays::SegmentCount };
  for (const char* k : known)
  {
    if (arrayName == k)
    {
      std::string s = k;
      s[0] = static_cast<char>(s[0] - 'A' + 'a');
      return s;
    }
  }
  return arrayName;
}

std::string ViewPartPrefix(int view)
{
  return "v" + std::to_string(view) + ".";
}

namespace
{
/// Copies the attributes of `from` whose names start with `oldPrefix` into `to`, with that
/// prefix replaced by `newPrefix`.
void CopyRenamed(const Imf::Header& from, Imf::Header& to, const std::string& oldPrefix,
  const std::string& newPrefix)
{
  for (auto it = from.begin(); it != from.end(); ++it)
  {
    const std::string name = it.name();
    if (name.compare(0, oldPrefix.size(), oldPrefix) == 0)
    {
      to.insert(newPrefix + name.substr(oldPrefix.size()), it.attribute());
    }
  }
}
}

void WriteSetFieldData(vtkFieldData* fd, Imf::Header& header, std::vector<std::string>& warnings)
{
  // Written as a single data set's field data into a scratch header, then renamed: one typed
  // encoding for both (pxi.field* -> pxi.setfield*).
  Imf::Header scratch;
  Imf::StringVector names;
  for (int f = 0; fd && f < fd->GetNumberOfArrays(); ++f)
  {
    std::string warning, error;
    vtkAbstractArray* a = fd->GetAbstractArray(f);
    if (!WriteFieldArray(a, scratch, warning, error))
    {
      warnings.push_back("Set field data not stored: " + error);
      continue;
    }
    if (!warning.empty())
    {
      warnings.push_back(warning);
    }
    names.push_back(a->GetName());
  }
  scratch.insert("pxi.fields", Imf::StringVectorAttribute(names));
  CopyRenamed(scratch, header, "pxi.field", "pxi.setfield");
}

bool ReadSetFieldData(const Imf::Header& header, vtkFieldData* fd, std::string& error)
{
  Imf::Header scratch;
  CopyRenamed(header, scratch, "pxi.setfield", "pxi.field");
  if (!ReadFieldData(scratch, fd, error))
  {
    error = "the set's field data: " + error;
    return false;
  }
  return true;
}

std::vector<std::string> ChannelNames(
  const std::string& partName, const std::string& arrayName, int components)
{
  std::vector<std::string> names;
  if (arrayName == contract::arrays::Reference && components == 4)
  {
    for (const char* c : { "R", "G", "B", "A" })
    {
      names.push_back(partName + "." + c);
    }
    return names;
  }
  if (arrayName == contract::arrays::Opacity && components == 1)
  {
    names.push_back(partName + ".A");
    return names;
  }
  int width = 2;
  for (int n = components - 1; n >= 100; n /= 10)
  {
    ++width;
  }
  for (int k = 0; k < components; ++k)
  {
    std::string digits = std::to_string(k);
    names.push_back(partName + "." + std::string(width - digits.size(), '0') + digits);
  }
  return names;
}

double HalfScale(double maxAbs)
{
  double scale = 1.0;
  while (maxAbs * scale > HalfMax)
  {
    scale *= 0.5;
  }
  return scale;
}

//------------------------------------------------------------------------------------------------
namespace
{
template <class T>
std::vector<T> Values(vtkDataArray* a)
{
  const vtkIdType n = a->GetNumberOfValues();
  std::vector<T> v(static_cast<std::size_t>(n));
  const int nc = a->GetNumberOfComponents();
  for (vtkIdType i = 0; i < n; ++i)
  {
    v[static_cast<std::size_t>(i)] = static_cast<T>(a->GetComponent(i / nc, static_cast<int>(i % nc)));
  }
  return v;
}
}

bool WriteFieldArray(
  vtkAbstractArray* array, Imf::Header& header, std::string& warning, std::string& error)
{
  warning.clear();
  error.clear();
  const char* cname = array ? array->GetName() : nullptr;
  if (!cname || !*cname)
  {
    error = "a field-data array has no name";
    return false;
  }
  const std::string name = cname;
  const std::string key = "pxi.field." + name;
  if (key.size() > 200)
  {
    error = "field-data array name '" + name + "' is too long for an EXR attribute";
    return false;
  }
  const int nc = array->GetNumberOfComponents();
  const vtkIdType n = array->GetNumberOfValues();

  if (auto* s = vtkStringArray::SafeDownCast(array))
  {
    if (n == 1)
    {
      header.insert(key, Imf::StringAttribute(s->GetValue(0)));
    }
    else
    {
      Imf::StringVector v;
      for (vtkIdType i = 0; i < n; ++i)
      {
        v.push_back(s->GetValue(i));
      }
      header.insert(key, Imf::StringVectorAttribute(v));
    }
  }
  else if (auto* d = vtkDoubleArray::SafeDownCast(array))
  {
    const std::vector<double> v = Values<double>(d);
    if (n == 1)
    {
      header.insert(key, Imf::DoubleAttribute(v[0]));
    }
    else if (n == 2)
    {
      header.insert(key, Imf::V2dAttribute(Imath::V2d(v[0], v[1])));
    }
    else if (n == 3)
    {
      header.insert(key, Imf::V3dAttribute(Imath::V3d(v[0], v[1], v[2])));
    }
    else
    {
      header.insert(key, DoubleListAttribute(DoubleList{ v }));
    }
  }
  else if (auto* f = vtkFloatArray::SafeDownCast(array))
  {
    const std::vector<float> v = Values<float>(f);
    if (n == 1)
    {
      header.insert(key, Imf::FloatAttribute(v[0]));
    }
    else
    {
      header.insert(key, Imf::FloatVectorAttribute(v));
    }
  }
  else if (auto* ia = vtkIntArray::SafeDownCast(array))
  {
    const std::vector<int> v = Values<int>(ia);
    if (n == 1)
    {
      header.insert(key, Imf::IntAttribute(v[0]));
    }
    else if (n == 2)
    {
      header.insert(key, Imf::V2iAttribute(Imath::V2i(v[0], v[1])));
    }
    else if (n == 3)
    {
      header.insert(key, Imf::V3iAttribute(Imath::V3i(v[0], v[1], v[2])));
    }
    else
    {
      header.insert(key, IntListAttribute(IntList{ v }));
    }
  }
  else if (auto* da = vtkDataArray::SafeDownCast(array))
  {
    // Any other numeric type: its values as doubles, and its VTK type id to rebuild it.
    const std::vector<double> v = Values<double>(da);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double orig = da->GetComponent(i / nc, static_cast<int>(i % nc));
      if (orig != v[static_cast<std::size_t>(i)] || std::fabs(orig) > 9007199254740992.0)
      {
        warning = "field-data array '" + name + "' has values that doubles cannot hold exactly";
        break;
      }
    }
    header.insert(key, DoubleListAttribute(DoubleList{ v }));
    header.insert("pxi.fieldType." + name, Imf::IntAttribute(da->GetDataType()));
  }
  else
  {
    error = std::string("field-data array '") + name + "' of class " + array->GetClassName() +
      " cannot be stored (numeric and string arrays only)";
    return false;
  }
  if (nc != 1)
  {
    header.insert("pxi.fieldComponents." + name, Imf::IntAttribute(nc));
  }
  return true;
}

//------------------------------------------------------------------------------------------------
namespace
{
template <class A>
const A* Find(const Imf::Header& h, const std::string& name)
{
  return h.findTypedAttribute<A>(name);
}

template <class ArrayT, class T>
vtkSmartPointer<vtkAbstractArray> Make(const std::vector<T>& v, int nc)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetNumberOfComponents(nc);
  a->SetNumberOfValues(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), v[i]);
  }
  return a;
}

/// The usual concrete class of a VTK numeric type (vtkDataArray::CreateDataArray would give the
/// fixed-size vtkTypeUInt8Array and friends, whose class names differ).
vtkDataArray* CreateNumericArray(int type)
{
  switch (type)
  {
    case VTK_BIT:
      return vtkBitArray::New();
    case VTK_CHAR:
      return vtkCharArray::New();
    case VTK_SIGNED_CHAR:
      return vtkSignedCharArray::New();
    case VTK_UNSIGNED_CHAR:
      return vtkUnsignedCharArray::New();
    case VTK_SHORT:
      return vtkShortArray::New();
    case VTK_UNSIGNED_SHORT:
      return vtkUnsignedShortArray::New();
    case VTK_INT:
      return vtkIntArray::New();
    case VTK_UNSIGNED_INT:
      return vtkUnsignedIntArray::New();
    case VTK_LONG:
      return vtkLongArray::New();
    case VTK_UNSIGNED_LONG:
      return vtkUnsignedLongArray::New();
    case VTK_LONG_LONG:
      return vtkLongLongArray::New();
    case VTK_UNSIGNED_LONG_LONG:
      return vtkUnsignedLongLongArray::New();
    case VTK_ID_TYPE:
      return vtkIdTypeArray::New();
    case VTK_FLOAT:
      return vtkFloatArray::New();
    case VTK_DOUBLE:
      return vtkDoubleArray::New();
    default:
      return nullptr;
  }
}
}

bool ReadFieldData(const Imf::Header& header, vtkFieldData* fd, std::string& error)
{
  const auto* list = Find<Imf::StringVectorAttribute>(header, "pxi.fields");
  if (!list)
  {
    error = "the header has no pxi.fields list";
    return false;
  }
  std::vector<vtkSmartPointer<vtkAbstractArray>> arrays;
  for (const std::string& name : list->value())
  {
    const std::string key = "pxi.field." + name;
    auto it = header.find(key);
    if (it == header.end())
    {
      error = "field-data entry '" + name + "' is listed but its attribute " + key + " is missing";
      return false;
    }
    const Imf::Attribute& attr = it.attribute();
    const std::string type = attr.typeName();
    int nc = 1;
    if (const auto* c = Find<Imf::IntAttribute>(header, "pxi.fieldComponents." + name))
    {
      nc = c->value();
    }
    if (nc < 1 || nc > MaxComponents)
    {
      error = "field-data entry '" + name + "' has an invalid number of components " +
        std::to_string(nc);
      return false;
    }
    std::vector<double> dv;
    bool isDouble = true;
    vtkSmartPointer<vtkAbstractArray> array;
    if (type == "string")
    {
      auto s = vtkSmartPointer<vtkStringArray>::New();
      s->SetNumberOfComponents(nc);
      s->InsertNextValue(static_cast<const Imf::StringAttribute&>(attr).value());
      array = s;
      isDouble = false;
    }
    else if (type == "stringvector")
    {
      auto s = vtkSmartPointer<vtkStringArray>::New();
      s->SetNumberOfComponents(nc);
      for (const std::string& v : static_cast<const Imf::StringVectorAttribute&>(attr).value())
      {
        s->InsertNextValue(v);
      }
      array = s;
      isDouble = false;
    }
    else if (type == "double")
    {
      dv = { static_cast<const Imf::DoubleAttribute&>(attr).value() };
    }
    else if (type == "v2d")
    {
      const auto& v = static_cast<const Imf::V2dAttribute&>(attr).value();
      dv = { v.x, v.y };
    }
    else if (type == "v3d")
    {
      const auto& v = static_cast<const Imf::V3dAttribute&>(attr).value();
      dv = { v.x, v.y, v.z };
    }
    else if (type == DoubleListAttribute::staticTypeName())
    {
      dv = static_cast<const DoubleListAttribute&>(attr).value().Values;
    }
    else if (type == "float")
    {
      array = Make<vtkFloatArray>(std::vector<float>{ static_cast<const Imf::FloatAttribute&>(attr).value() }, nc);
      isDouble = false;
    }
    else if (type == "floatvector")
    {
      array = Make<vtkFloatArray>(static_cast<const Imf::FloatVectorAttribute&>(attr).value(), nc);
      isDouble = false;
    }
    else if (type == "int")
    {
      array = Make<vtkIntArray>(std::vector<int>{ static_cast<const Imf::IntAttribute&>(attr).value() }, nc);
      isDouble = false;
    }
    else if (type == "v2i")
    {
      const auto& v = static_cast<const Imf::V2iAttribute&>(attr).value();
      array = Make<vtkIntArray>(std::vector<int>{ v.x, v.y }, nc);
      isDouble = false;
    }
    else if (type == "v3i")
    {
      const auto& v = static_cast<const Imf::V3iAttribute&>(attr).value();
      array = Make<vtkIntArray>(std::vector<int>{ v.x, v.y, v.z }, nc);
      isDouble = false;
    }
    else if (type == IntListAttribute::staticTypeName())
    {
      array = Make<vtkIntArray>(static_cast<const IntListAttribute&>(attr).value().Values, nc);
      isDouble = false;
    }
    else
    {
      error = "field-data entry '" + name + "' has unsupported attribute type '" + type + "'";
      return false;
    }

    if (isDouble)
    {
      if (const auto* t = Find<Imf::IntAttribute>(header, "pxi.fieldType." + name))
      {
        vtkDataArray* created = CreateNumericArray(t->value());
        if (!created)
        {
          error = "field-data entry '" + name + "' has an unknown VTK type id " +
            std::to_string(t->value());
          return false;
        }
        array.TakeReference(created);
      }
      else
      {
        array = vtkSmartPointer<vtkDoubleArray>::New();
      }
    }
    const std::size_t count = isDouble ? dv.size() : static_cast<std::size_t>(array->GetNumberOfValues());
    if (count % static_cast<std::size_t>(nc) != 0)
    {
      error = "field-data entry '" + name + "' has " + std::to_string(count) +
        " values, which is not a whole number of tuples of " + std::to_string(nc) + " components";
      return false;
    }
    if (isDouble)
    {
      auto* da = vtkDataArray::SafeDownCast(array);
      da->SetNumberOfComponents(nc);
      da->SetNumberOfTuples(static_cast<vtkIdType>(count / nc));
      for (std::size_t i = 0; i < count; ++i)
      {
        da->SetComponent(static_cast<vtkIdType>(i / nc), static_cast<int>(i % nc), dv[i]);
      }
    }
    array->SetName(name.c_str());
    arrays.push_back(array);
  }
  for (auto& a : arrays)
  {
    fd->AddArray(a);
  }
  return true;
}

//------------------------------------------------------------------------------------------------
namespace
{
constexpr std::uint64_t FnvOffset = 14695981039346656037ull;
constexpr std::uint64_t FnvPrime = 1099511628211ull;

inline std::uint64_t FnvBytes(std::uint64_t h, const unsigned char* b, std::size_t n)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    h = (h ^ b[i]) * FnvPrime;
  }
  return h;
}

/// An output stream that hashes what OpenEXR writes into it.
class HashOStream : public Imf::OStream
{
public:
  HashOStream()
    : Imf::OStream("checksum")
  {
  }
  void write(const char c[], int n) override
  {
    this->Hash = FnvBytes(this->Hash, reinterpret_cast<const unsigned char*>(c),
      static_cast<std::size_t>(n > 0 ? n : 0));
    this->Pos += static_cast<uint64_t>(n > 0 ? n : 0);
  }
  uint64_t tellp() override { return this->Pos; }
  void seekp(uint64_t pos) override { this->Pos = pos; }
  std::uint64_t Hash = FnvOffset;
  uint64_t Pos = 0;
};

bool IsPxi(const char* name)
{
  return std::strncmp(name, "pxi.", 4) == 0 && std::strcmp(name, AttributeChecksumsKey) != 0;
}
}

std::uint64_t PixelChecksum(const std::vector<const float*>& planes, std::size_t count)
{
  std::uint64_t lane[4] = { FnvOffset, FnvOffset ^ 1, FnvOffset ^ 2, FnvOffset ^ 3 };
  for (const float* plane : planes)
  {
    std::size_t i = 0;
    std::uint32_t w[4];
    for (; i + 4 <= count; i += 4)
    {
      std::memcpy(w, plane + i, sizeof(w));
      lane[0] = (lane[0] ^ w[0]) * FnvPrime;
      lane[1] = (lane[1] ^ w[1]) * FnvPrime;
      lane[2] = (lane[2] ^ w[2]) * FnvPrime;
      lane[3] = (lane[3] ^ w[3]) * FnvPrime;
    }
    for (; i < count; ++i)
    {
      std::memcpy(w, plane + i, sizeof(std::uint32_t));
      lane[i % 4] = (lane[i % 4] ^ w[0]) * FnvPrime;
    }
  }
  std::uint64_t h = FnvOffset;
  for (std::uint64_t l : lane)
  {
    unsigned char b[8];
    for (int k = 0; k < 8; ++k)
    {
      b[k] = static_cast<unsigned char>(l >> (8 * k));
    }
    h = FnvBytes(h, b, 8);
  }
  return h;
}

std::uint64_t AttributeChecksum(const Imf::Attribute& attribute)
{
  HashOStream os;
  const char* type = attribute.typeName();
  os.write(type, static_cast<int>(std::strlen(type)) + 1);
  attribute.writeValueTo(os, 2);
  return os.Hash;
}

std::string Hex64(std::uint64_t v)
{
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

void AddChecksums(Imf::Header& header, std::uint64_t pixels)
{
  header.insert(PixelChecksumKey, Imf::StringAttribute(Hex64(pixels)));
  Imf::StringVector list;
  for (auto it = header.begin(); it != header.end(); ++it)
  {
    if (IsPxi(it.name()))
    {
      list.push_back(std::string(it.name()) + " " + Hex64(AttributeChecksum(it.attribute())));
    }
  }
  header.insert(AttributeChecksumsKey, Imf::StringVectorAttribute(list));
}

bool HasChecksums(const Imf::Header& header)
{
  return header.find(PixelChecksumKey) != header.end() ||
    header.find(AttributeChecksumsKey) != header.end();
}

bool VerifyAttributes(
  const Imf::Header& header, const std::string& part, std::uint64_t& pixels, std::string& error)
{
  const std::string where = " of part '" + part + "'";
  const auto* list = header.findTypedAttribute<Imf::StringVectorAttribute>(AttributeChecksumsKey);
  const auto* px = header.findTypedAttribute<Imf::StringAttribute>(PixelChecksumKey);
  if (!list || !px)
  {
    error = std::string("the checksum attributes") + where + " are missing or damaged";
    return false;
  }
  std::set<std::string> listed;
  for (const std::string& entry : list->value())
  {
    const std::size_t space = entry.rfind(' ');
    if (space == std::string::npos || entry.size() - space != 17)
    {
      error = std::string("the attribute checksum list") + where + " is damaged";
      return false;
    }
    const std::string name = entry.substr(0, space);
    listed.insert(name);
    auto it = header.find(name);
    if (it == header.end())
    {
      error = "attribute '" + name + "'" + where + " is missing (damaged name?)";
      return false;
    }
    if (Hex64(AttributeChecksum(it.attribute())) != entry.substr(space + 1))
    {
      error = "attribute '" + name + "'" + where + " does not match its checksum";
      return false;
    }
  }
  for (auto it = header.begin(); it != header.end(); ++it)
  {
    if (IsPxi(it.name()) && !listed.count(it.name()))
    {
      error = std::string("attribute '") + it.name() + "'" + where +
        " is not covered by the checksums (damaged name?)";
      return false;
    }
  }
  char* end = nullptr;
  const std::string& hex = px->value();
  pixels = std::strtoull(hex.c_str(), &end, 16);
  if (hex.size() != 16 || !end || *end)
  {
    error = std::string("the pixel checksum") + where + " is damaged";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------------------------
MemoryIStream::MemoryIStream(const char* data, std::size_t size)
  : Imf::IStream("memory")
  , Data(data)
  , Size(size)
{
}

bool MemoryIStream::read(char c[], int n)
{
  if (n < 0 || this->Pos > this->Size || static_cast<std::size_t>(n) > this->Size - this->Pos)
  {
    throw IEX_NAMESPACE::InputExc("unexpected end of the bundle in memory");
  }
  std::memcpy(c, this->Data + this->Pos, static_cast<std::size_t>(n));
  this->Pos += static_cast<std::size_t>(n);
  return this->Pos < this->Size;
}

uint64_t MemoryIStream::tellg()
{
  return this->Pos;
}

void MemoryIStream::seekg(uint64_t pos)
{
  this->Pos = static_cast<std::size_t>(pos);
}
}
}

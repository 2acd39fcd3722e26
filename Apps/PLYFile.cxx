// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "PLYFile.h"

#include "FileBytes.h"
#include "NumberText.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <set>

namespace dmlscli
{
namespace
{
// A header is a few hundred bytes; this bound keeps a file of comments from
// claiming memory. ASCII lines are bounded for the same reason.
constexpr std::uint64_t MaximumHeaderBytes = 1 << 20;
constexpr std::size_t MaximumLineBytes = 1 << 20;

enum class PlyType : unsigned char
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

struct TypeInfo
{
  const char* Name;
  const char* Alias;
  std::size_t Size;
  int VTKType;
  bool Integer;
  double Lowest;
  double Highest;
};

const TypeInfo& Info(PlyType type)
{
  static const TypeInfo table[] = {
    { "char", "int8", 1, VTK_SIGNED_CHAR, true, -128.0, 127.0 },
    { "uchar", "uint8", 1, VTK_UNSIGNED_CHAR, true, 0.0, 255.0 },
    { "short", "int16", 2, VTK_SHORT, true, -32768.0, 32767.0 },
    { "ushort", "uint16", 2, VTK_UNSIGNED_SHORT, true, 0.0, 65535.0 },
    { "int", "int32", 4, VTK_INT, true, -2147483648.0, 2147483647.0 },
    { "uint", "uint32", 4, VTK_UNSIGNED_INT, true, 0.0, 4294967295.0 },
    { "float",
      "float32",
      4,
      VTK_FLOAT,
      false,
      -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity() },
    { "double",
      "float64",
      8,
      VTK_DOUBLE,
      false,
      -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity() },
  };
  return table[static_cast<int>(type)];
}

bool ParseType(const std::string& word, PlyType& type)
{
  for (int t = 0; t <= static_cast<int>(PlyType::Float64); ++t)
  {
    const TypeInfo& info = Info(static_cast<PlyType>(t));
    if (word == info.Name || word == info.Alias)
    {
      type = static_cast<PlyType>(t);
      return true;
    }
  }
  return false;
}

enum class PlyFormat
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

struct PlyProperty
{
  std::string Name;
  bool List = false;
  PlyType CountType = PlyType::UInt8;
  PlyType Type = PlyType::Float32;
};

struct PlyElement
{
  std::string Name;
  std::uint64_t Count = 0;
  std::vector<PlyProperty> Properties;
};

struct PlyHeader
{
  PlyFormat Format = PlyFormat::Ascii;
  std::vector<PlyElement> Elements;
};

bool HostIsLittleEndian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

std::vector<std::string> Words(const std::string& line)
{
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && IsSpace(line[i]))
    {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && !IsSpace(line[i]))
    {
      ++i;
    }
    if (i > start)
    {
      words.push_back(line.substr(start, i - start));
    }
  }
  return words;
}

std::string AtLine(const FileBytes& file)
{
  return "header line " + std::to_string(file.GetLineNumber()) + ": ";
}

PlyHeader ReadHeader(FileBytes& file)
{
  if (file.GetSize() == 0)
  {
    throw Error("the file is empty");
  }
  char magic[4] = { 0, 0, 0, 0 };
  const std::size_t got = file.Peek(magic, 4);
  if (got < 4 || std::memcmp(magic, "ply", 3) != 0 || (magic[3] != '\n' && magic[3] != '\r'))
  {
    throw Error("not a PLY file: it does not start with a 'ply' line");
  }
  PlyHeader header;
  bool haveFormat = false;
  bool ended = false;
  std::string line;
  file.ReadLine(line, MaximumLineBytes);
  while (file.ReadLine(line, MaximumLineBytes))
  {
    if (file.GetOffset() > MaximumHeaderBytes)
    {
      break;
    }
    const std::vector<std::string> words = Words(line);
    if (words.empty())
    {
      continue;
    }
    const std::string& keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info")
    {
      continue;
    }
    if (keyword == "end_header")
    {
      ended = true;
      break;
    }
    if (keyword == "format")
    {
      if (haveFormat)
      {
        throw Error(AtLine(file) + "a second format line");
      }
      if (words.size() != 3)
      {
        throw Error(
          AtLine(file) + "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      }
      if (words[1] == "ascii")
      {
        header.Format = PlyFormat::Ascii;
      }
      else if (words[1] == "binary_little_endian")
      {
        header.Format = PlyFormat::BinaryLittleEndian;
      }
      else if (words[1] == "binary_big_endian")
      {
        header.Format = PlyFormat::BinaryBigEndian;
      }
      else
      {
        throw Error(AtLine(file) + "unknown format " + Quote(words[1]));
      }
      if (words[2] != "1.0" && words[2] != "1")
      {
        throw Error(AtLine(file) + "unsupported PLY version " + Quote(words[2]));
      }
      haveFormat = true;
    }
    else if (keyword == "element")
    {
      if (words.size() != 3)
      {
        throw Error(AtLine(file) + "expected 'element <name> <count>'");
      }
      PlyElement element;
      element.Name = words[1];
      if (!ParseCount(words[2], element.Count))
      {
        throw Error(AtLine(file) + "the count of element " + Quote(words[1]) + " is " +
          Quote(words[2]) + ", not a non-negative integer below 2^64");
      }
      for (const PlyElement& other : header.Elements)
      {
        if (other.Name == element.Name)
        {
          throw Error(AtLine(file) + "a second element " + Quote(element.Name));
        }
      }
      header.Elements.push_back(element);
    }
    else if (keyword == "property")
    {
      if (header.Elements.empty())
      {
        throw Error(AtLine(file) + "a property before any element");
      }
      PlyProperty property;
      bool known = true;
      std::string unknown;
      if (words.size() == 5 && words[1] == "list")
      {
        property.List = true;
        property.Name = words[4];
        if (!ParseType(words[2], property.CountType))
        {
          known = false;
          unknown = words[2];
        }
        else if (!ParseType(words[3], property.Type))
        {
          known = false;
          unknown = words[3];
        }
        else if (!Info(property.CountType).Integer)
        {
          throw Error(AtLine(file) + "the length of list " + Quote(property.Name) +
            " has the non-integer type " + Quote(words[2]));
        }
      }
      else if (words.size() == 3 && words[1] != "list")
      {
        property.Name = words[2];
        if (!ParseType(words[1], property.Type))
        {
          known = false;
          unknown = words[1];
        }
      }
      else
      {
        throw Error(AtLine(file) +
          "expected 'property <type> <name>' or 'property list <count type> <type> <name>'");
      }
      if (!known)
      {
        throw Error(
          AtLine(file) + "unknown property type " + Quote(unknown) + " of " + Quote(property.Name));
      }
      PlyElement& element = header.Elements.back();
      for (const PlyProperty& other : element.Properties)
      {
        if (other.Name == property.Name)
        {
          throw Error(AtLine(file) + "a second property " + Quote(property.Name) + " in element " +
            Quote(element.Name));
        }
      }
      element.Properties.push_back(property);
    }
    else
    {
      throw Error(AtLine(file) + "unknown header keyword " + Quote(keyword));
    }
  }
  if (!ended)
  {
    throw Error(file.GetOffset() > MaximumHeaderBytes
        ? "no end_header line in the first MiB: not a PLY header"
        : "the header has no end_header line (truncated file?)");
  }
  if (!haveFormat)
  {
    throw Error("the header has no format line");
  }
  return header;
}

// Smallest number of bytes one instance of an element can take in the file.
std::uint64_t MinimumInstanceBytes(const PlyElement& element, PlyFormat format)
{
  std::uint64_t bytes = 0;
  for (const PlyProperty& property : element.Properties)
  {
    if (format == PlyFormat::Ascii)
    {
      bytes += 2; // one digit and a separator
    }
    else
    {
      bytes += Info(property.List ? property.CountType : property.Type).Size;
    }
  }
  return bytes;
}

bool LooksLikeText(FileBytes& file)
{
  unsigned char bytes[64];
  const std::size_t count = file.Peek(bytes, sizeof(bytes));
  if (count < 16)
  {
    return false;
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    const char c = static_cast<char>(bytes[i]);
    const bool numeric =
      (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
    if (!numeric && !IsSpace(c))
    {
      return false;
    }
  }
  return true;
}

void CheckDeclaredSizes(const PlyHeader& header, FileBytes& file)
{
  // The last ASCII value may lack its line break.
  const std::uint64_t available = file.GetRemaining() + (header.Format == PlyFormat::Ascii ? 1 : 0);
  std::uint64_t needed = 0;
  for (const PlyElement& element : header.Elements)
  {
    const std::uint64_t instance = MinimumInstanceBytes(element, header.Format);
    if (instance == 0 || element.Count == 0)
    {
      continue;
    }
    const std::uint64_t left = available - std::min(needed, available);
    if (element.Count > left / instance)
    {
      if (header.Format != PlyFormat::Ascii && LooksLikeText(file))
      {
        throw Error("the header declares binary data but the data is ASCII text");
      }
      throw Error("the header declares " + std::to_string(element.Count) + " " +
        Quote(element.Name) + " elements, more than the " + std::to_string(file.GetRemaining()) +
        " bytes after the header can hold: the file is truncated or its header is wrong");
    }
    needed += element.Count * instance;
  }
}

/**
 * True when the elements have fixed-size records and the rest of the file holds
 * exactly their bytes: binary data whose bytes happen to be digits and blanks
 * must not be taken for text.
 */
bool HoldsBinaryPayload(const FileBytes& file, const PlyHeader& header)
{
  std::uint64_t expected = 0;
  for (const PlyElement& element : header.Elements)
  {
    std::uint64_t record = 0;
    for (const PlyProperty& property : element.Properties)
    {
      if (property.List)
      {
        return false;
      }
      record += Info(property.Type).Size;
    }
    if (record > 0 &&
      element.Count > (std::numeric_limits<std::uint64_t>::max() - expected) / record)
    {
      return false;
    }
    expected += element.Count * record;
  }
  return expected == file.GetRemaining();
}

double DecodeBinary(const unsigned char* bytes, PlyType type, bool swap)
{
  unsigned char b[8];
  const std::size_t size = Info(type).Size;
  std::memcpy(b, bytes, size);
  if (swap)
  {
    std::reverse(b, b + size);
  }
  switch (type)
  {
    case PlyType::Int8:
    {
      std::int8_t v;
      std::memcpy(&v, b, 1);
      return v;
    }
    case PlyType::UInt8:
      return b[0];
    case PlyType::Int16:
    {
      std::int16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case PlyType::UInt16:
    {
      std::uint16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case PlyType::Int32:
    {
      std::int32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case PlyType::UInt32:
    {
      std::uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case PlyType::Float32:
    {
      float v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case PlyType::Float64:
    {
      double v;
      std::memcpy(&v, b, 8);
      return v;
    }
  }
  return 0.0;
}

// Where the value of one vertex property goes; a null array skips it.
struct Target
{
  vtkDataArray* Array = nullptr;
  int Component = 0;
};

class ElementReader
{
public:
  ElementReader(FileBytes& file, const PlyHeader& header)
    : File(file)
    , Format(header.Format)
    , Swap((header.Format == PlyFormat::BinaryLittleEndian) != HostIsLittleEndian())
  {
  }

  // Reads every instance of `element`; `targets` (one per property) receive
  // the values, or the element is skipped when it is null.
  void Read(const PlyElement& element, const std::vector<Target>* targets)
  {
    if (element.Properties.empty())
    {
      return;
    }
    if (this->Format == PlyFormat::Ascii)
    {
      this->ReadAscii(element, targets);
    }
    else
    {
      this->ReadBinary(element, targets);
    }
  }

private:
  [[noreturn]] void Truncated(const PlyElement& element, std::uint64_t instance) const
  {
    throw Error("the file ends inside " + Quote(element.Name) + " element " +
      std::to_string(instance) + " of " + std::to_string(element.Count) +
      ": the file is truncated or its header is wrong");
  }

  void ReadBinary(const PlyElement& element, const std::vector<Target>* targets)
  {
    const bool hasList = std::any_of(element.Properties.begin(),
      element.Properties.end(),
      [](const PlyProperty& p) { return p.List; });
    if (!targets && !hasList)
    {
      // Sizes were checked against the file, the product cannot overflow.
      if (!this->File.Skip(element.Count * MinimumInstanceBytes(element, this->Format)))
      {
        this->Truncated(element, element.Count);
      }
      return;
    }
    unsigned char bytes[8];
    for (std::uint64_t i = 0; i < element.Count; ++i)
    {
      for (std::size_t p = 0; p < element.Properties.size(); ++p)
      {
        const PlyProperty& property = element.Properties[p];
        const PlyType type = property.List ? property.CountType : property.Type;
        if (!this->File.Read(bytes, Info(type).Size))
        {
          this->Truncated(element, i);
        }
        const double value = DecodeBinary(bytes, type, this->Swap);
        if (property.List)
        {
          if (value < 0)
          {
            throw Error(Quote(element.Name) + " element " + std::to_string(i) + ": list " +
              Quote(property.Name) + " has the negative length " +
              std::to_string(static_cast<long long>(value)));
          }
          const std::uint64_t skip = static_cast<std::uint64_t>(value) * Info(property.Type).Size;
          if (skip > this->File.GetRemaining() || !this->File.Skip(skip))
          {
            this->Truncated(element, i);
          }
        }
        else if (targets && (*targets)[p].Array)
        {
          (*targets)[p].Array->SetComponent(
            static_cast<vtkIdType>(i), (*targets)[p].Component, value);
        }
      }
    }
  }

  void ReadAscii(const PlyElement& element, const std::vector<Target>* targets)
  {
    std::string line;
    std::vector<std::string> words;
    for (std::uint64_t i = 0; i < element.Count; ++i)
    {
      do
      {
        if (!this->File.ReadLine(line, MaximumLineBytes))
        {
          this->Truncated(element, i);
        }
      } while (line.find_first_not_of(" \t\r\v\f") == std::string::npos);
      if (!targets)
      {
        continue;
      }
      words = Words(line);
      std::size_t next = 0;
      for (std::size_t p = 0; p < element.Properties.size(); ++p)
      {
        const PlyProperty& property = element.Properties[p];
        const PlyType type = property.List ? property.CountType : property.Type;
        const double value = this->Value(element, i, words, next, type);
        if (property.List)
        {
          if (value < 0)
          {
            throw Error(
              this->Where(element, i) + "list " + Quote(property.Name) + " has a negative length");
          }
          if (value > static_cast<double>(words.size() - next))
          {
            throw Error(this->Where(element, i) + "list " + Quote(property.Name) + " declares " +
              std::to_string(static_cast<long long>(value)) + " values, the line has fewer");
          }
          for (std::size_t k = 0; k < static_cast<std::size_t>(value); ++k)
          {
            this->Value(element, i, words, next, property.Type);
          }
        }
        else if ((*targets)[p].Array)
        {
          (*targets)[p].Array->SetComponent(
            static_cast<vtkIdType>(i), (*targets)[p].Component, value);
        }
      }
      if (next != words.size())
      {
        throw Error(this->Where(element, i) + "more values than the " +
          std::to_string(element.Properties.size()) + " properties the header declares");
      }
    }
  }

  std::string Where(const PlyElement& element, std::uint64_t instance) const
  {
    return "line " + std::to_string(this->File.GetLineNumber()) + " (" + Quote(element.Name) +
      " element " + std::to_string(instance) + "): ";
  }

  double Value(const PlyElement& element,
    std::uint64_t instance,
    const std::vector<std::string>& words,
    std::size_t& next,
    PlyType type) const
  {
    if (next >= words.size())
    {
      throw Error(this->Where(element, instance) + "expected " +
        std::to_string(element.Properties.size()) + " values, found " +
        std::to_string(words.size()));
    }
    const std::string& word = words[next++];
    const TypeInfo& info = Info(type);
    double value = 0.0;
    if (!ParseReal(word, value) || (info.Integer && std::floor(value) != value) ||
      value < info.Lowest || value > info.Highest)
    {
      const bool binary = std::any_of(word.begin(),
        word.end(),
        [](char c)
        { return static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f; });
      if (binary)
      {
        throw Error(this->Where(element, instance) +
          "binary bytes where the header (format ascii) promises text");
      }
      throw Error(
        this->Where(element, instance) + Quote(word) + " is not a valid " + info.Name + " value");
    }
    if (type == PlyType::Float32 && std::isfinite(value) &&
      std::fabs(value) > std::numeric_limits<float>::max())
    {
      throw Error(this->Where(element, instance) + Quote(word) + " is out of range for float");
    }
    return value;
  }

  FileBytes& File;
  PlyFormat Format;
  bool Swap;
};

const PlyProperty* FindScalar(const PlyElement& element, const char* name, PlyType* type = nullptr)
{
  for (const PlyProperty& property : element.Properties)
  {
    if (property.Name == name && !property.List)
    {
      if (type)
      {
        *type = property.Type;
      }
      return &property;
    }
  }
  return nullptr;
}

std::size_t IndexOf(const PlyElement& element, const std::string& name)
{
  for (std::size_t p = 0; p < element.Properties.size(); ++p)
  {
    if (element.Properties[p].Name == name)
    {
      return p;
    }
  }
  return element.Properties.size();
}

vtkSmartPointer<vtkDataArray> NewArray(int vtkType,
  const char* name,
  int components,
  vtkIdType tuples)
{
  vtkSmartPointer<vtkDataArray> array =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtkType));
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

vtkSmartPointer<vtkPolyData> ReadVertices(FileBytes& file, const PlyHeader& header)
{
  const PlyElement* vertex = nullptr;
  for (const PlyElement& element : header.Elements)
  {
    if (element.Name == "vertex")
    {
      vertex = &element;
    }
  }
  if (!vertex)
  {
    throw Error("the file has no 'vertex' element");
  }
  for (const char* axis : { "x", "y", "z" })
  {
    if (!FindScalar(*vertex, axis))
    {
      throw Error(std::string("the vertex element has no scalar property '") + axis + "'");
    }
  }
  if (header.Format != PlyFormat::Ascii && !HoldsBinaryPayload(file, header) && LooksLikeText(file))
  {
    throw Error("the header declares binary data but the data is ASCII text");
  }

  const vtkIdType count = static_cast<vtkIdType>(vertex->Count);
  std::vector<Target> targets(vertex->Properties.size());
  auto assign = [&](const char* name, vtkDataArray* array, int component) {
    targets[IndexOf(*vertex, name)] = Target{ array, component };
  };
  auto wide = [](PlyType type)
  { return type == PlyType::Float64 || type == PlyType::Int32 || type == PlyType::UInt32; };

  PlyType tx, ty, tz;
  FindScalar(*vertex, "x", &tx);
  FindScalar(*vertex, "y", &ty);
  FindScalar(*vertex, "z", &tz);
  const bool doublePoints = wide(tx) || wide(ty) || wide(tz);
  auto coordinates = NewArray(doublePoints ? VTK_DOUBLE : VTK_FLOAT, "Points", 3, count);
  assign("x", coordinates, 0);
  assign("y", coordinates, 1);
  assign("z", coordinates, 2);

  vtkSmartPointer<vtkDataArray> normals;
  PlyType nx, ny, nz;
  if (FindScalar(*vertex, "nx", &nx) && FindScalar(*vertex, "ny", &ny) &&
    FindScalar(*vertex, "nz", &nz))
  {
    const bool doubleNormals =
      nx == PlyType::Float64 || ny == PlyType::Float64 || nz == PlyType::Float64;
    normals = NewArray(doubleNormals ? VTK_DOUBLE : VTK_FLOAT, "Normals", 3, count);
    assign("nx", normals, 0);
    assign("ny", normals, 1);
    assign("nz", normals, 2);
  }

  vtkSmartPointer<vtkDataArray> colors;
  PlyType r, g, b, a;
  if (FindScalar(*vertex, "red", &r) && FindScalar(*vertex, "green", &g) &&
    FindScalar(*vertex, "blue", &b) && r == PlyType::UInt8 && g == PlyType::UInt8 &&
    b == PlyType::UInt8)
  {
    const bool alpha = FindScalar(*vertex, "alpha", &a) && a == PlyType::UInt8;
    colors = NewArray(VTK_UNSIGNED_CHAR, "Colors", alpha ? 4 : 3, count);
    assign("red", colors, 0);
    assign("green", colors, 1);
    assign("blue", colors, 2);
    if (alpha)
    {
      assign("alpha", colors, 3);
    }
  }

  std::vector<vtkSmartPointer<vtkDataArray>> arrays;
  for (std::size_t p = 0; p < vertex->Properties.size(); ++p)
  {
    const PlyProperty& property = vertex->Properties[p];
    if (targets[p].Array || property.List)
    {
      continue;
    }
    arrays.push_back(NewArray(Info(property.Type).VTKType, property.Name.c_str(), 1, count));
    targets[p] = Target{ arrays.back(), 0 };
  }

  ElementReader reader(file, header);
  for (const PlyElement& element : header.Elements)
  {
    const bool isVertex = &element == vertex;
    reader.Read(element, isVertex ? &targets : nullptr);
    if (isVertex)
    {
      // What follows the vertices is not needed.
      break;
    }
  }

  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  vtkPointData* pointData = output->GetPointData();
  for (const auto& array : arrays)
  {
    pointData->AddArray(array);
  }
  if (normals)
  {
    pointData->SetNormals(normals);
  }
  if (colors)
  {
    pointData->SetScalars(colors);
  }
  return output;
}

// ---------------------------------------------------------------------------
// Writing

struct Column
{
  std::string Name;
  PlyType Type;
  vtkDataArray* Array;
  int Component;
};

void Encode(double value, PlyType type, unsigned char* out, bool swap)
{
  unsigned char b[8];
  switch (type)
  {
    case PlyType::Int8:
    {
      const std::int8_t v = static_cast<std::int8_t>(value);
      std::memcpy(b, &v, 1);
      break;
    }
    case PlyType::UInt8:
    {
      const std::uint8_t v = static_cast<std::uint8_t>(value);
      std::memcpy(b, &v, 1);
      break;
    }
    case PlyType::Int16:
    {
      const std::int16_t v = static_cast<std::int16_t>(value);
      std::memcpy(b, &v, 2);
      break;
    }
    case PlyType::UInt16:
    {
      const std::uint16_t v = static_cast<std::uint16_t>(value);
      std::memcpy(b, &v, 2);
      break;
    }
    case PlyType::Int32:
    {
      const std::int32_t v = static_cast<std::int32_t>(value);
      std::memcpy(b, &v, 4);
      break;
    }
    case PlyType::UInt32:
    {
      const std::uint32_t v = static_cast<std::uint32_t>(value);
      std::memcpy(b, &v, 4);
      break;
    }
    case PlyType::Float32:
    {
      const float v = static_cast<float>(value);
      std::memcpy(b, &v, 4);
      break;
    }
    case PlyType::Float64:
      std::memcpy(b, &value, 8);
      break;
  }
  const std::size_t size = Info(type).Size;
  if (swap)
  {
    std::reverse(b, b + size);
  }
  std::memcpy(out, b, size);
}

// The PLY type that holds every value of `array` exactly, if there is one.
PlyType ColumnType(vtkDataArray* array, int component)
{
  switch (array->GetDataType())
  {
    case VTK_SIGNED_CHAR:
      return PlyType::Int8;
    case VTK_UNSIGNED_CHAR:
    case VTK_BIT:
      return PlyType::UInt8;
    case VTK_SHORT:
      return PlyType::Int16;
    case VTK_UNSIGNED_SHORT:
      return PlyType::UInt16;
    case VTK_INT:
      return PlyType::Int32;
    case VTK_UNSIGNED_INT:
      return PlyType::UInt32;
    case VTK_FLOAT:
      return PlyType::Float32;
    case VTK_DOUBLE:
      return PlyType::Float64;
    default:
      break;
  }
  // char, long and 64-bit integers (vtkIdType): PLY has no 64-bit integer,
  // use the narrowest 32-bit type that holds the values.
  double range[2] = { 0.0, 0.0 };
  if (array->GetNumberOfTuples() > 0)
  {
    array->GetRange(range, component);
  }
  if (range[0] >= -2147483648.0 && range[1] <= 2147483647.0)
  {
    return PlyType::Int32;
  }
  if (range[0] >= 0.0 && range[1] <= 4294967295.0)
  {
    return PlyType::UInt32;
  }
  return PlyType::Float64;
}

std::string PropertyName(const char* name, int index)
{
  std::string text = name && *name ? name : "array" + std::to_string(index);
  for (char& c : text)
  {
    if (IsSpace(c) || static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
    {
      c = '_';
    }
  }
  return text;
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadPLY(const std::string& path)
{
  FileBytes file(path);
  const PlyHeader header = ReadHeader(file);
  CheckDeclaredSizes(header, file);
  return ReadVertices(file, header);
}

void WritePLY(vtkPolyData* data, const std::string& path, std::vector<std::string>& notes)
{
  const vtkIdType count = data->GetNumberOfPoints();
  std::vector<Column> columns;
  std::set<std::string> used;
  auto add = [&](const std::string& name, PlyType type, vtkDataArray* array, int component)
  {
    columns.push_back(Column{ name, type, array, component });
    used.insert(name);
  };

  vtkDataArray* coordinates = data->GetPoints() ? data->GetPoints()->GetData() : nullptr;
  if (count > 0 && !coordinates)
  {
    throw Error("no point coordinates to write");
  }
  const PlyType pointType =
    coordinates && coordinates->GetDataType() == VTK_FLOAT ? PlyType::Float32 : PlyType::Float64;
  add("x", pointType, coordinates, 0);
  add("y", pointType, coordinates, 1);
  add("z", pointType, coordinates, 2);

  vtkPointData* pointData = data->GetPointData();
  vtkDataArray* normals = pointData->GetNormals();
  if (!normals)
  {
    normals = pointData->GetArray("Normals");
  }
  if (normals && normals->GetNumberOfComponents() == 3)
  {
    const PlyType type = normals->GetDataType() == VTK_DOUBLE ? PlyType::Float64 : PlyType::Float32;
    add("nx", type, normals, 0);
    add("ny", type, normals, 1);
    add("nz", type, normals, 2);
  }
  else
  {
    normals = nullptr;
  }
  vtkDataArray* colors = pointData->GetArray("Colors");
  if (colors && colors->GetDataType() == VTK_UNSIGNED_CHAR &&
    (colors->GetNumberOfComponents() == 3 || colors->GetNumberOfComponents() == 4))
  {
    add("red", PlyType::UInt8, colors, 0);
    add("green", PlyType::UInt8, colors, 1);
    add("blue", PlyType::UInt8, colors, 2);
    if (colors->GetNumberOfComponents() == 4)
    {
      add("alpha", PlyType::UInt8, colors, 3);
    }
  }
  else
  {
    colors = nullptr;
  }

  for (int a = 0; a < pointData->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* abstract = pointData->GetAbstractArray(a);
    vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
    if (array && (array == normals || array == colors))
    {
      continue;
    }
    const std::string name = PropertyName(abstract->GetName(), a);
    if (!array)
    {
      notes.push_back("array " + Quote(name) + " is not numeric and is not written to " + path);
    }
    else if (array->GetNumberOfComponents() != 1)
    {
      notes.push_back("array " + Quote(name) + " has " +
        std::to_string(array->GetNumberOfComponents()) +
        " components and is not written to PLY (one value per property)");
    }
    else if (used.count(name))
    {
      notes.push_back(
        "array " + Quote(name) + " clashes with another PLY property and is not written");
    }
    else
    {
      add(name, ColumnType(array, 0), array, 0);
    }
  }

  vtkCellArray* polys = data->GetPolys();
  const vtkIdType faceCount = polys ? polys->GetNumberOfCells() : 0;
  if (faceCount > 0 && count > std::numeric_limits<std::int32_t>::max())
  {
    throw Error("too many points for PLY faces with int vertex indices");
  }

  std::string head = "ply\nformat binary_little_endian 1.0\ncomment written by delaunaymls\n";
  head += "element vertex " + std::to_string(count) + "\n";
  for (const Column& column : columns)
  {
    head += std::string("property ") + Info(column.Type).Name + " " + column.Name + "\n";
  }
  if (faceCount > 0)
  {
    head += "element face " + std::to_string(faceCount) + "\n";
    head += "property list uchar int vertex_indices\n";
  }
  head += "end_header\n";

  const bool swap = !HostIsLittleEndian();
  FileOutput file(path);
  file.Put(head);
  std::size_t recordSize = 0;
  for (const Column& column : columns)
  {
    recordSize += Info(column.Type).Size;
  }
  std::vector<unsigned char> record(recordSize);
  for (vtkIdType i = 0; i < count; ++i)
  {
    unsigned char* out = record.data();
    for (const Column& column : columns)
    {
      Encode(column.Array->GetComponent(i, column.Component), column.Type, out, swap);
      out += Info(column.Type).Size;
    }
    file.Put(record.data(), record.size());
  }
  if (faceCount > 0)
  {
    vtkNew<vtkIdList> ids;
    std::vector<unsigned char> face;
    polys->InitTraversal();
    while (polys->GetNextCell(ids))
    {
      const vtkIdType size = ids->GetNumberOfIds();
      if (size > 255)
      {
        throw Error(
          "a polygon with " + std::to_string(size) + " vertices does not fit a PLY uchar list");
      }
      face.resize(1 + 4 * static_cast<std::size_t>(size));
      face[0] = static_cast<unsigned char>(size);
      for (vtkIdType k = 0; k < size; ++k)
      {
        Encode(static_cast<double>(ids->GetId(k)), PlyType::Int32, &face[1 + 4 * k], swap);
      }
      file.Put(face.data(), face.size());
    }
  }
  file.Close();
}
} // namespace dmlscli

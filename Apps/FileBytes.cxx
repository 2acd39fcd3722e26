// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "FileBytes.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace dmlscli
{
namespace
{
constexpr std::size_t BufferSize = 1 << 20;

std::string SystemMessage(int error)
{
  std::string text = std::strerror(error);
  if (!text.empty())
  {
    text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  }
  return text;
}
} // namespace

std::string Quote(const std::string& text, std::size_t maximumLength)
{
  static const char* hex = "0123456789abcdef";
  std::string quoted = "'";
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    if (i == maximumLength)
    {
      quoted += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c >= 0x7f)
    {
      quoted += "\\x";
      quoted += hex[c >> 4];
      quoted += hex[c & 15];
    }
    else
    {
      quoted += static_cast<char>(c);
    }
  }
  return quoted + "'";
}

std::uint64_t CheckReadableFile(const std::string& path)
{
  namespace fs = std::filesystem;
  if (path.empty())
  {
    throw Error("empty file name");
  }
  std::error_code code;
  const fs::file_status status = fs::status(path, code);
  if (code || !fs::exists(status))
  {
    const int error = code ? code.value() : ENOENT;
    throw Error("cannot read " + Quote(path, 1000) + ": " + SystemMessage(error));
  }
  if (fs::is_directory(status))
  {
    throw Error(Quote(path, 1000) + " is a directory, not a file");
  }
  if (!fs::is_regular_file(status))
  {
    throw Error(Quote(path, 1000) + " is not a regular file");
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file)
  {
    throw Error("cannot read " + Quote(path, 1000) + ": " + SystemMessage(errno));
  }
  std::fclose(file);
  const std::uintmax_t size = fs::file_size(path, code);
  if (code)
  {
    throw Error("cannot read " + Quote(path, 1000) + ": " + SystemMessage(code.value()));
  }
  return static_cast<std::uint64_t>(size);
}

FileBytes::FileBytes(const std::string& path)
  : Path(path)
{
  this->Size = CheckReadableFile(path);
  this->File = std::fopen(path.c_str(), "rb");
  if (!this->File)
  {
    throw Error("cannot read " + Quote(path, 1000) + ": " + SystemMessage(errno));
  }
  // Small files do not need a large buffer.
  this->Buffer.resize(
    static_cast<std::size_t>(std::min<std::uint64_t>(this->Size + 1, BufferSize)));
}

FileBytes::~FileBytes()
{
  if (this->File)
  {
    std::fclose(this->File);
  }
}

bool FileBytes::Fill()
{
  if (this->Position > 0)
  {
    std::memmove(
      this->Buffer.data(), this->Buffer.data() + this->Position, this->End - this->Position);
    this->End -= this->Position;
    this->Position = 0;
  }
  if (this->End == this->Buffer.size())
  {
    return true;
  }
  const std::size_t got =
    std::fread(this->Buffer.data() + this->End, 1, this->Buffer.size() - this->End, this->File);
  if (got == 0 && std::ferror(this->File))
  {
    throw Error("cannot read " + Quote(this->Path, 1000) + ": input/output error");
  }
  this->End += got;
  return got > 0;
}

bool FileBytes::Read(void* destination, std::size_t count)
{
  char* out = static_cast<char*>(destination);
  while (count > 0)
  {
    if (this->Position == this->End && !this->Fill())
    {
      return false;
    }
    const std::size_t chunk = std::min(count, this->End - this->Position);
    std::memcpy(out, this->Buffer.data() + this->Position, chunk);
    this->Position += chunk;
    this->Offset += chunk;
    out += chunk;
    count -= chunk;
  }
  return true;
}

bool FileBytes::Skip(std::uint64_t count)
{
  while (count > 0)
  {
    if (this->Position == this->End && !this->Fill())
    {
      return false;
    }
    const std::size_t chunk =
      static_cast<std::size_t>(std::min<std::uint64_t>(count, this->End - this->Position));
    this->Position += chunk;
    this->Offset += chunk;
    count -= chunk;
  }
  return true;
}

std::size_t FileBytes::Peek(void* destination, std::size_t count)
{
  count = std::min(count, this->Buffer.size());
  while (this->End - this->Position < count && this->Fill())
  {
  }
  const std::size_t available = std::min(count, this->End - this->Position);
  std::memcpy(destination, this->Buffer.data() + this->Position, available);
  return available;
}

bool FileBytes::ReadLine(std::string& line, std::size_t maximumLength)
{
  line.clear();
  bool any = false;
  for (;;)
  {
    if (this->Position == this->End && !this->Fill())
    {
      break;
    }
    any = true;
    const char* begin = this->Buffer.data() + this->Position;
    const char* end = this->Buffer.data() + this->End;
    const char* newline = static_cast<const char*>(std::memchr(begin, '\n', end - begin));
    const char* stop = newline ? newline : end;
    line.append(begin, stop);
    const std::size_t consumed = static_cast<std::size_t>(stop - begin) + (newline ? 1 : 0);
    this->Position += consumed;
    this->Offset += consumed;
    if (line.size() > maximumLength)
    {
      throw Error("line " + std::to_string(this->LineNumber + 1) + " is longer than " +
        std::to_string(maximumLength) + " bytes");
    }
    if (newline)
    {
      break;
    }
  }
  if (!any)
  {
    return false;
  }
  if (!line.empty() && line.back() == '\r')
  {
    line.pop_back();
  }
  ++this->LineNumber;
  return true;
}
FileOutput::FileOutput(const std::string& path)
  : Path(path)
{
  this->File = std::fopen(path.c_str(), "wb");
  if (!this->File)
  {
    throw Error("cannot write " + Quote(path, 1000) + ": " + SystemMessage(errno));
  }
  this->Buffer.reserve(BufferSize);
}

FileOutput::~FileOutput()
{
  if (this->File)
  {
    std::fclose(this->File);
  }
}

void FileOutput::Put(const void* bytes, std::size_t count)
{
  const unsigned char* begin = static_cast<const unsigned char*>(bytes);
  this->Buffer.insert(this->Buffer.end(), begin, begin + count);
  if (this->Buffer.size() >= BufferSize)
  {
    this->Flush();
  }
}

void FileOutput::Close()
{
  this->Flush();
  std::FILE* file = this->File;
  this->File = nullptr;
  if (std::fclose(file) != 0)
  {
    this->Fail();
  }
}

void FileOutput::Flush()
{
  if (!this->Buffer.empty() &&
    std::fwrite(this->Buffer.data(), 1, this->Buffer.size(), this->File) != this->Buffer.size())
  {
    this->Fail();
  }
  this->Buffer.clear();
}

void FileOutput::Fail() const
{
  throw Error("cannot write " + Quote(this->Path, 1000) + ": " + SystemMessage(errno));
}
} // namespace dmlscli

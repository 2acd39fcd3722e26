// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "FuzzSupport.h"

#include <cmath>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <sys/mman.h>
#include <unistd.h>

namespace dmlsfuzz
{
void Fail(const std::string& what)
{
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

bool Strict()
{
  static const bool strict = std::getenv("DMLS_FUZZ_STRICT") != nullptr;
  return strict;
}

std::uint8_t ByteReader::Byte()
{
  return this->Position < this->Size ? this->Data[this->Position++] : 0;
}

std::uint16_t ByteReader::Word()
{
  const std::uint16_t low = this->Byte();
  return static_cast<std::uint16_t>(low | (this->Byte() << 8));
}

double ByteReader::RawDouble()
{
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i)
  {
    bits |= static_cast<std::uint64_t>(this->Byte()) << (8 * i);
  }
  double value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

MemoryFile::MemoryFile(const char* name)
{
  this->Descriptor = memfd_create(name, 0);
  if (this->Descriptor < 0)
  {
    Fail(std::string("memfd_create: ") + std::strerror(errno));
  }
  this->Name = "/proc/self/fd/" + std::to_string(this->Descriptor);
}

MemoryFile::~MemoryFile()
{
  if (this->Descriptor >= 0)
  {
    close(this->Descriptor);
  }
}

void MemoryFile::Assign(const std::uint8_t* data, std::size_t size)
{
  if (ftruncate(this->Descriptor, 0) != 0)
  {
    Fail(std::string("ftruncate: ") + std::strerror(errno));
  }
  std::size_t done = 0;
  while (done < size)
  {
    const ssize_t wrote =
      pwrite(this->Descriptor, data + done, size - done, static_cast<off_t>(done));
    if (wrote <= 0)
    {
      Fail(std::string("pwrite: ") + std::strerror(errno));
    }
    done += static_cast<std::size_t>(wrote);
  }
}
bool Usable(const double* xyz)
{
  for (int a = 0; a < 3; ++a)
  {
    if (!(std::abs(xyz[a]) <= 1e300))
    {
      return false;
    }
  }
  return true;
}
} // namespace dmlsfuzz

// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Helpers shared by the fuzz targets: a reader of typed values from the fuzz
 * input, an in-memory file the CLI readers can open by name, and a way to
 * report a broken invariant so that libFuzzer (or the replay driver) records
 * the input.
 */
#ifndef dmlsfuzz_FuzzSupport_h
#define dmlsfuzz_FuzzSupport_h

#include <cstddef>
#include <cstdint>
#include <string>

namespace dmlsfuzz
{
/** Prints what broke and aborts: libFuzzer saves the input as a crash. */
[[noreturn]] void Fail(const std::string& what);

/**
 * True when DMLS_FUZZ_STRICT is set: the targets then also check what is known
 * to be broken (see Testing/Fuzz/known-bugs), so that those inputs fail until
 * it is fixed while the fuzzers look for new problems without it.
 */
bool Strict();

/**
 * True when the algorithm layer uses the point: every coordinate finite and
 * within +-1e300 (beyond, the local frame would overflow; such points are
 * reported like NaN).
 */
bool Usable(const double* xyz);

/** Fails unless `condition` holds. */
inline void Expect(bool condition, const char* what)
{
  if (!condition)
  {
    Fail(what);
  }
}

/** Takes values from the front of the input; yields zeros once it is used up. */
class ByteReader
{
public:
  ByteReader(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }

  std::size_t Remaining() const { return this->Size - this->Position; }
  std::uint8_t Byte();
  std::uint16_t Word();
  /** Eight raw bytes as a double: any bit pattern, NaN and infinities included. */
  double RawDouble();
  /** A signed byte in [-128, 127]. */
  int Signed() { return static_cast<int>(static_cast<std::int8_t>(this->Byte())); }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Position = 0;
};

/**
 * A file that lives in memory (memfd) and is named by a /proc/self/fd path,
 * which the readers open like any regular file. Created once per process.
 */
class MemoryFile
{
public:
  explicit MemoryFile(const char* name);
  ~MemoryFile();
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  /** Replaces the content with `size` bytes. */
  void Assign(const std::uint8_t* data, std::size_t size);
  const std::string& Path() const { return this->Name; }

private:
  int Descriptor = -1;
  std::string Name;
};
} // namespace dmlsfuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);

#endif

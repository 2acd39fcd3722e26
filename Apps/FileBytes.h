// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file FileBytes.h
 * @brief buffered, bounds-checked reading of a regular file for the readers of delaunaymls
 *
 * The readers of the program never trust sizes written inside a file: they
 * compare them with the real size reported here before allocating anything.
 */
#ifndef dmlscli_FileBytes_h
#define dmlscli_FileBytes_h

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace dmlscli
{
/** A failure the program reports as one line and a non-zero exit status. */
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/**
 * Throws an Error unless `path` names an existing, readable regular file.
 * Returns its size in bytes.
 */
std::uint64_t CheckReadableFile(const std::string& path);

/** Quotes a path or a token for a message; control and non-ASCII bytes are escaped. */
std::string Quote(const std::string& text, std::size_t maximumLength = 60);

class FileBytes
{
public:
  /** Opens `path` (checked with CheckReadableFile) for reading. */
  explicit FileBytes(const std::string& path);
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;

  /** Size of the file when it was opened. */
  std::uint64_t GetSize() const { return this->Size; }
  /** Bytes consumed so far. */
  std::uint64_t GetOffset() const { return this->Offset; }
  /** Bytes left according to the size at opening; the real end may come earlier. */
  std::uint64_t GetRemaining() const
  {
    return this->Size > this->Offset ? this->Size - this->Offset : 0;
  }
  /** Number of the line ReadLine returned last (1-based). */
  std::uint64_t GetLineNumber() const { return this->LineNumber; }

  /** Copies `count` bytes; returns false (having consumed what was there) at the end of the file.
   */
  bool Read(void* destination, std::size_t count);
  /** Skips `count` bytes; returns false when the file ends first. */
  bool Skip(std::uint64_t count);
  /** Copies up to `count` following bytes without consuming them; returns how many. */
  std::size_t Peek(void* destination, std::size_t count);

  /**
   * Reads the next line without its "\n" or "\r\n". Returns false at the end of
   * the file when nothing is left. Throws when a line exceeds `maximumLength`,
   * which bounds the memory a file without line breaks can claim.
   */
  bool ReadLine(std::string& line, std::size_t maximumLength);

private:
  bool Fill();

  std::string Path;
  std::FILE* File = nullptr;
  std::vector<char> Buffer;
  std::size_t Position = 0;
  std::size_t End = 0;
  std::uint64_t Size = 0;
  std::uint64_t Offset = 0;
  std::uint64_t LineNumber = 0;
};

/** Buffered writing of a new file; every failure (disk full included) throws an Error. */
class FileOutput
{
public:
  explicit FileOutput(const std::string& path);
  ~FileOutput();
  FileOutput(const FileOutput&) = delete;
  FileOutput& operator=(const FileOutput&) = delete;

  void Put(const void* bytes, std::size_t count);
  void Put(const std::string& text) { this->Put(text.data(), text.size()); }
  /** Flushes and closes; only a file closed without an exception is complete. */
  void Close();

private:
  void Flush();
  [[noreturn]] void Fail() const;

  std::string Path;
  std::FILE* File = nullptr;
  std::vector<unsigned char> Buffer;
};
} // namespace dmlscli

#endif

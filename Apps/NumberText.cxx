// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "NumberText.h"

#include <charconv>
#include <system_error>

namespace dmlscli
{
namespace
{
// std::from_chars does not take a leading '+', which some writers emit.
const char* SkipPlus(const std::string& text)
{
  const char* begin = text.data();
  if (text.size() > 1 && begin[0] == '+' && begin[1] != '-' && begin[1] != '+')
  {
    ++begin;
  }
  return begin;
}
} // namespace

bool ParseReal(const std::string& text, double& value, bool* outOfRange)
{
  if (outOfRange)
  {
    *outOfRange = false;
  }
  if (text.empty())
  {
    return false;
  }
  const char* end = text.data() + text.size();
  const std::from_chars_result result = std::from_chars(SkipPlus(text), end, value);
  if (outOfRange && result.ptr == end && result.ec == std::errc::result_out_of_range)
  {
    *outOfRange = true;
  }
  return result.ec == std::errc() && result.ptr == end;
}

bool ParseCount(const std::string& text, std::uint64_t& value)
{
  if (text.empty())
  {
    return false;
  }
  const char* begin = SkipPlus(text);
  const char* end = text.data() + text.size();
  if (begin == end || *begin == '-')
  {
    return false;
  }
  const std::from_chars_result result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end;
}

bool ParseInteger(const std::string& text, long long& value, bool* outOfRange)
{
  if (outOfRange)
  {
    *outOfRange = false;
  }
  if (text.empty())
  {
    return false;
  }
  const char* end = text.data() + text.size();
  const std::from_chars_result result = std::from_chars(SkipPlus(text), end, value);
  if (outOfRange && result.ptr == end && result.ec == std::errc::result_out_of_range)
  {
    *outOfRange = true;
  }
  return result.ec == std::errc() && result.ptr == end;
}

std::string FormatReal(double value)
{
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string FormatReal(float value)
{
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}
} // namespace dmlscli

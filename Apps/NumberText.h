// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file NumberText.h
 * @brief locale-independent, whole-token number parsing and shortest round-trip printing
 */
#ifndef dmlscli_NumberText_h
#define dmlscli_NumberText_h

#include <cstdint>
#include <string>

namespace dmlscli
{
/** Whitespace of the C locale, whatever the current locale. */
inline bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/**
 * Parses the whole of `text` as a decimal real number ("nan" and "inf" are
 * accepted: files may hold them). A leading '+' is allowed. Returns false on
 * anything else; `outOfRange` then tells whether the text was a number beyond
 * the range of double.
 */
bool ParseReal(const std::string& text, double& value, bool* outOfRange = nullptr);

/** Parses the whole of `text` as a decimal integer, without a sign ('+' aside). */
bool ParseCount(const std::string& text, std::uint64_t& value);

/** Parses the whole of `text` as a decimal integer with an optional sign. */
bool ParseInteger(const std::string& text, long long& value, bool* outOfRange = nullptr);

/** The shortest text that reads back as exactly `value`. */
std::string FormatReal(double value);
std::string FormatReal(float value);
} // namespace dmlscli

#endif

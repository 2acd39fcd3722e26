// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file CommandLine.h
 * @brief the options of delaunaymls: strict parsing straight into the filter, and the usage text
 *
 * The defaults shown by --help are read from a fresh vtkDelaunayMLSSmoothing,
 * so they cannot drift from the filter's.
 */
#ifndef dmlscli_CommandLine_h
#define dmlscli_CommandLine_h

#include "FileBytes.h"

#include <string>

class vtkDelaunayMLSSmoothing;

namespace dmlscli
{
/** A malformed command line (exit status 2). */
class UsageError : public Error
{
public:
  using Error::Error;
};

struct Settings
{
  std::string Input;
  std::string Output;
  std::string Outliers;
  std::string Surface;
  std::string PreliminarySurface;
  std::string FinalSurface;
  std::string Balls;
  bool Force = false;
  bool Quiet = false;
  bool Help = false;
  bool Version = false;
};

/**
 * Parses the arguments, setting the parameters of `filter` as they come.
 * Throws UsageError naming the offending option. --help and --version win
 * over everything else.
 */
void ParseCommandLine(int argc,
  const char* const* argv,
  vtkDelaunayMLSSmoothing* filter,
  Settings& settings);

/** The --help text. */
std::string Usage();

/**
 * Appends the option that sets the parameter a filter message names, e.g.
 * "Rho must be > 0" gives "Rho must be > 0 (option --rho)".
 */
std::string WithOptionName(const std::string& message);
} // namespace dmlscli

#endif

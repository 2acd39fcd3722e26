// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// The main() of a fuzz target built without libFuzzer: runs the target once on
// every file named on the command line (folders: every file inside, in name
// order). A broken invariant aborts, as it does under libFuzzer; options that
// start with '-' (libFuzzer's) are ignored.
#include "FuzzSupport.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace
{
bool RunFile(const std::filesystem::path& path)
{
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
  {
    std::fprintf(stderr, "cannot read %s\n", path.string().c_str());
    return false;
  }
  const std::vector<char> bytes(
    (std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  std::printf("running %s (%zu bytes)\n", path.string().c_str(), bytes.size());
  std::fflush(stdout);
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  LLVMFuzzerInitialize(&argc, &argv);
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (!argument.empty() && argument[0] == '-')
    {
      continue;
    }
    const std::filesystem::path path(argument);
    if (std::filesystem::is_directory(path))
    {
      std::vector<std::filesystem::path> inside;
      for (const auto& entry : std::filesystem::directory_iterator(path))
      {
        if (entry.is_regular_file())
        {
          inside.push_back(entry.path());
        }
      }
      std::sort(inside.begin(), inside.end());
      files.insert(files.end(), inside.begin(), inside.end());
    }
    else
    {
      files.push_back(path);
    }
  }
  int failed = 0;
  for (const auto& file : files)
  {
    failed += RunFile(file) ? 0 : 1;
  }
  std::printf("%zu inputs run, %d unreadable\n", files.size() - failed, failed);
  return failed == 0 && !files.empty() ? 0 : 1;
}

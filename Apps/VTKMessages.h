// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file VTKMessages.h
 * @brief VTK's errors and warnings as one-line messages of the program
 *
 * VTK prints "ERROR: In file, line N / vtkClass (0x...): text" blocks and, when
 * an algorithm fails, a dump of the pipeline request. The program shows users
 * one line per message instead: warnings go to stderr at once, errors are kept
 * by the active MessageCapture so the caller can report the reason of a
 * failure as its own error line.
 */
#ifndef dmlscli_VTKMessages_h
#define dmlscli_VTKMessages_h

#include "vtkObject.h"
#include "vtkWeakPointer.h"

#include <string>
#include <utility>
#include <vector>

namespace dmlscli
{
/** Reduces a VTK message to its text, on one line. */
std::string CondenseMessage(const std::string& text);

/**
 * Replaces VTK's output window: warnings become "PROGRAM: warning: text" on
 * stderr, errors are stored by the active MessageCapture (or printed on one
 * line when there is none) and debug text is dropped.
 */
void InstallOutputWindow(const std::string& program);

/**
 * While it lives, collects the errors VTK reports, both through the output
 * window and from the objects it observes. Captures do not nest.
 */
class MessageCapture
{
public:
  MessageCapture();
  ~MessageCapture();
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;

  /** Takes the errors and warnings `object` reports (events stay with it only). */
  void Observe(vtkObject* object);

  const std::vector<std::string>& GetErrors() const { return this->Errors; }
  bool HasErrors() const { return !this->Errors.empty(); }

  /** Stores an error or prints a warning; used by the output window and the observers. */
  void AddError(const std::string& text);
  void AddWarning(const std::string& text);

private:
  std::vector<std::string> Errors;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> Observers;
};
} // namespace dmlscli

#endif

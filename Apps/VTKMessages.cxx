// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "VTKMessages.h"

#include "vtkCommand.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <cctype>
#include <iostream>

namespace dmlscli
{
namespace
{
std::string Program = "delaunaymls";
MessageCapture* Active = nullptr;

// The executive's report of a failed request repeats the algorithm's own
// error and dumps the whole request.
bool IsEcho(const std::string& text)
{
  return text.find("returned failure for request") != std::string::npos;
}

bool StartsWith(const std::string& text, const char* prefix)
{
  return text.compare(0, std::char_traits<char>::length(prefix), prefix) == 0;
}

// Removes "vtkClassName (0x1234abcd): " from the start of a message.
std::string WithoutObject(const std::string& line)
{
  const std::size_t space = line.find(" (");
  if (space == std::string::npos || space == 0)
  {
    return line;
  }
  for (std::size_t i = 0; i < space; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (!std::isalnum(c) && c != '_' && c != ':')
    {
      return line;
    }
  }
  const std::size_t close = line.find("): ", space);
  if (close == std::string::npos || line.find(' ', space + 2) < close)
  {
    return line;
  }
  return line.substr(close + 3);
}

void PrintLine(const char* kind, const std::string& text)
{
  if (!text.empty())
  {
    std::cerr << Program << ": " << kind << text << std::endl;
  }
}

class OutputWindow : public vtkOutputWindow
{
public:
  static OutputWindow* New();
  vtkTypeMacro(OutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override { PrintLine("", CondenseMessage(text ? text : "")); }
  void DisplayErrorText(const char* text) override
  {
    const std::string message = text ? text : "";
    if (Active)
    {
      Active->AddError(message);
    }
    else if (!IsEcho(message))
    {
      PrintLine("error: ", CondenseMessage(message));
    }
  }
  void DisplayWarningText(const char* text) override
  {
    PrintLine("warning: ", CondenseMessage(text ? text : ""));
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayDebugText(const char*) override {}

protected:
  OutputWindow() = default;
  ~OutputWindow() override = default;

private:
  OutputWindow(const OutputWindow&) = delete;
  void operator=(const OutputWindow&) = delete;
};
vtkStandardNewMacro(OutputWindow);

class Observer : public vtkCommand
{
public:
  static Observer* New() { return new Observer; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    if (!this->Capture)
    {
      return;
    }
    if (event == vtkCommand::ErrorEvent)
    {
      this->Capture->AddError(text);
    }
    else
    {
      this->Capture->AddWarning(text);
    }
  }
  MessageCapture* Capture = nullptr;
};
} // namespace

std::string CondenseMessage(const std::string& text)
{
  std::string result;
  bool started = false;
  std::size_t begin = 0;
  while (begin <= text.size())
  {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos)
    {
      end = text.size();
    }
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
    {
      line.pop_back();
    }
    const std::size_t first = line.find_first_not_of(" \t");
    line = first == std::string::npos ? std::string() : line.substr(first);
    if (!started)
    {
      if (line.empty() || StartsWith(line, "ERROR: In ") || StartsWith(line, "Warning: In ") ||
        StartsWith(line, "Generic Warning: In ") || StartsWith(line, "Debug: In "))
      {
        continue;
      }
      started = true;
      line = WithoutObject(line);
    }
    else if (line.empty())
    {
      break;
    }
    if (!result.empty())
    {
      result += ' ';
    }
    result += line;
  }
  return result;
}

void InstallOutputWindow(const std::string& program)
{
  Program = program;
  // VTK also logs errors and warnings to stderr through vtkLogger, several
  // lines each; the output window below is the only channel the user sees.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<OutputWindow> window;
  vtkOutputWindow::SetInstance(window);
}

MessageCapture::MessageCapture()
{
  Active = this;
}

MessageCapture::~MessageCapture()
{
  for (auto& observer : this->Observers)
  {
    if (vtkObject* object = observer.first)
    {
      object->RemoveObserver(observer.second);
    }
  }
  if (Active == this)
  {
    Active = nullptr;
  }
}

void MessageCapture::Observe(vtkObject* object)
{
  vtkNew<Observer> observer;
  observer->Capture = this;
  this->Observers.emplace_back(object, object->AddObserver(vtkCommand::ErrorEvent, observer));
  this->Observers.emplace_back(object, object->AddObserver(vtkCommand::WarningEvent, observer));
}

void MessageCapture::AddError(const std::string& text)
{
  if (!IsEcho(text))
  {
    const std::string message = CondenseMessage(text);
    if (!message.empty())
    {
      this->Errors.push_back(message);
    }
  }
}

void MessageCapture::AddWarning(const std::string& text)
{
  PrintLine("warning: ", CondenseMessage(text));
}
} // namespace dmlscli

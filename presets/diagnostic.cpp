// Diagnostic formatting shared by the CLI and the editor's status line.
#include "presets/diagnostic.h"

#include "presets/json_reader.h"

#include <algorithm>

namespace sky::presets {

std::string Diagnostic::ToString() const {
  // Keys are user data: escape them so a key cannot forge lines (e.g. "x\nother.json: ok").
  const std::string pointer = internal::Printable(this->pointer, 240);
  const std::string position = "line " + std::to_string(line) + ", column " + std::to_string(column);
  if (line > 0 && !pointer.empty()) return pointer + ": " + message + " (" + position + ")";
  if (line > 0) return position + ": " + message;
  if (!pointer.empty()) return pointer + ": " + message;
  return message;
}

const char* SeverityName(Severity severity) { return severity == Severity::kError ? "error" : "warning"; }

bool HasErrors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::kError; });
}

std::string JoinDiagnostics(const std::vector<Diagnostic>& diagnostics, Severity severity) {
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics) {
    if (diagnostic.severity != severity) continue;
    if (!text.empty()) text += "; ";
    text += diagnostic.ToString();
  }
  return text;
}

}  // namespace sky::presets

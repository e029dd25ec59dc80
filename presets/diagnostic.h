// A problem found while reading a preset: severity, the JSON pointer of the field, the message.
// Parse errors carry a line and column instead of a pointer.
#pragma once

#include <string>
#include <vector>

namespace sky::presets {

enum class Severity { kWarning, kError };

struct Diagnostic {
  Severity severity = Severity::kError;
  std::string pointer;  // JSON pointer of the offending value ("/mie/g"); empty for the whole document
  std::string message;  // e.g. "must be in [-0.999, 0.999], got 1.2"
  int line = 0;         // 1-based line of a parse error; 0 when the problem is not a parse error
  int column = 0;       // 1-based column, in bytes, of a parse error

  // "/mie/g: must be in [-0.999, 0.999], got 1.2", "line 3, column 7: syntax error ...",
  // "/sun/elevation_deg: must be a finite number, got 1e999 (line 2, column 30)", or the message alone.
  std::string ToString() const;
  bool operator==(const Diagnostic&) const = default;
};

// "error" or "warning".
const char* SeverityName(Severity severity);
bool HasErrors(const std::vector<Diagnostic>& diagnostics);
// The diagnostics of `severity`, each ToString(), joined with "; " (empty when there are none).
std::string JoinDiagnostics(const std::vector<Diagnostic>& diagnostics, Severity severity = Severity::kError);

}  // namespace sky::presets

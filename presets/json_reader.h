// Internal to sky::presets (not for other layers): strict JSON text to an ordered document, with
// line/column parse errors, a nesting limit, and duplicate keys and out-of-range numbers reported.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "presets/diagnostic.h"

namespace sky::presets::internal {

// Deeper documents are refused, so nothing downstream (validation, dumping) recurses without bound.
inline constexpr std::size_t kMaxNestingDepth = 64;
// Larger objects are refused: ordered_json looks keys up linearly, so this bounds the parse at
// O(text size x kMaxObjectMembers). A preset's largest object has 5 keys.
inline constexpr std::size_t kMaxObjectMembers = 256;
// Larger inputs are refused before parsing; presets are a few kilobytes.
inline constexpr std::size_t kMaxTextBytes = 1u << 20;

// The parsed document, or nullopt when the text is not JSON (empty, truncated, garbage, too deep).
// Errors are appended to `diagnostics`; a returned document may still have errors (duplicate keys).
// A number beyond the range of a double (1e999) is an error naming its JSON pointer.
std::optional<nlohmann::ordered_json> ReadJson(std::string_view text, std::vector<Diagnostic>& diagnostics,
                                               std::size_t max_bytes = kMaxTextBytes);

// 1-based line and column (in bytes) of a byte offset counted as nlohmann's lexer counts it.
struct TextPosition {
  int line;
  int column;
};
TextPosition PositionOfOffset(std::string_view text, std::size_t offset);

// Printable text for a message: bytes outside printable ASCII become \xNN, long text is cut.
std::string Printable(std::string_view text, std::size_t max_length = 120);

}  // namespace sky::presets::internal

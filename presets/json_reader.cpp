// A SAX handler over nlohmann's iterative parser that builds an ordered_json while tracking the
// JSON pointer of each value, so that depth, duplicate keys and overflowing numbers name the field.
#include "presets/json_reader.h"

#include <algorithm>
#include <cstdio>

namespace sky::presets::internal {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kNumberOverflow = 406;  // nlohmann's out_of_range.406: a number literal beyond a double

class DocumentBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  DocumentBuilder(std::string_view text, std::vector<Diagnostic>& diagnostics)
      : text_(text), diagnostics_(diagnostics) {}

  bool null() { return Add(nullptr); }
  bool boolean(bool value) { return Add(value); }
  bool number_integer(number_integer_t value) { return Add(value); }
  bool number_unsigned(number_unsigned_t value) { return Add(value); }
  bool number_float(number_float_t value, const string_t& /*token*/) { return Add(value); }
  bool string(string_t& value) { return Add(std::move(value)); }
  bool binary(binary_t& value) { return Add(Json::binary(std::move(value))); }

  bool start_object(std::size_t /*size*/) { return Open(Json::object()); }
  bool start_array(std::size_t /*size*/) { return Open(Json::array()); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }

  bool key(string_t& key) {
    Frame& frame = stack_.back();
    frame.key = std::move(key);
    if (frame.value->size() >= kMaxObjectMembers) {
      Error(PointerOfNext(), "an object may have at most " + std::to_string(kMaxObjectMembers) + " keys");
      failed_ = true;
      return false;  // stops the parser
    }
    if (frame.value->contains(frame.key)) {
      Error(PointerOfNext(), "duplicate key (each key may appear only once in an object)");
    }
    return true;
  }

  bool parse_error(std::size_t offset, const std::string& last_token, const Json::exception& error) {
    const TextPosition position = PositionOfOffset(text_, offset);
    failed_ = true;
    if (error.id == kNumberOverflow) {  // e.g. 1e999, which strtod turns into inf: name the field
      diagnostics_.push_back({Severity::kError, PointerOfNext(),
                              "must be a finite number, got " + Printable(last_token), position.line,
                              position.column});
      return false;
    }
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line 1, column 2: ...";
    // keep the part after the position, which we compute ourselves from the byte offset.
    std::string_view what = error.what();
    const std::size_t colon = what.find(": ");
    if (colon != std::string_view::npos) what.remove_prefix(colon + 2);
    diagnostics_.push_back({Severity::kError, "", Printable(what, 240), position.line, position.column});
    return false;
  }

  bool Failed() const { return failed_; }
  Json TakeRoot() { return std::move(root_); }

 private:
  struct Frame {
    Json* value;      // an open object or array, owned by its parent (or root_)
    std::string key;  // objects: the key of the value being read
  };

  Json* Insert(Json&& value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& frame = stack_.back();
    if (frame.value->is_array()) {
      frame.value->push_back(std::move(value));
      return &frame.value->back();
    }
    // Duplicate keys were reported in key(); the last value wins in the (rejected) document.
    Json& slot = (*frame.value)[frame.key];
    slot = std::move(value);
    return &slot;
  }

  bool Add(Json&& value) {
    Insert(std::move(value));
    return true;
  }

  bool Open(Json&& container) {
    if (stack_.size() >= kMaxNestingDepth) {
      Error(PointerOfNext(), "nesting is deeper than " + std::to_string(kMaxNestingDepth) + " levels");
      failed_ = true;
      return false;  // stops the parser
    }
    // A parent only grows while it is the innermost open container, so this pointer stays valid.
    stack_.push_back({Insert(std::move(container)), {}});
    return true;
  }

  bool Close() {
    stack_.pop_back();
    return true;
  }

  // The JSON pointer of the value the parser is about to deliver.
  std::string PointerOfNext() const {
    Json::json_pointer pointer;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Json& value = *stack_[i].value;
      if (value.is_object()) {
        pointer /= stack_[i].key;
      } else {
        const std::size_t size = value.size();
        pointer /= i + 1 == stack_.size() ? size : size - 1;
      }
    }
    return pointer.to_string();
  }

  void Error(std::string pointer, std::string message) {
    diagnostics_.push_back({Severity::kError, std::move(pointer), std::move(message)});
  }

  std::string_view text_;
  std::vector<Diagnostic>& diagnostics_;
  Json root_;
  std::vector<Frame> stack_;
  bool failed_ = false;
};

// "UTF-16 (little-endian)" and the like when the text starts with a UTF-16 or UTF-32 byte-order mark,
// or has the NUL bytes of one of those encodings around its first (ASCII) character.
std::optional<std::string> WideEncoding(std::string_view text) {
  const auto starts = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
  using namespace std::string_view_literals;
  if (starts("\xFF\xFE\0\0"sv)) return "UTF-32 (little-endian)";
  if (starts("\0\0\xFE\xFF"sv)) return "UTF-32 (big-endian)";
  if (starts("\xFF\xFE"sv)) return "UTF-16 (little-endian)";
  if (starts("\xFE\xFF"sv)) return "UTF-16 (big-endian)";
  if (text.size() >= 4) {
    const bool n0 = text[0] == '\0', n1 = text[1] == '\0', n2 = text[2] == '\0', n3 = text[3] == '\0';
    if (!n0 && n1 && n2 && n3) return "UTF-32 (little-endian)";
    if (n0 && n1 && n2 && !n3) return "UTF-32 (big-endian)";
    if (!n0 && n1 && !n2 && n3) return "UTF-16 (little-endian)";
    if (n0 && !n1 && n2 && !n3) return "UTF-16 (big-endian)";
  }
  return std::nullopt;
}

}  // namespace

TextPosition PositionOfOffset(std::string_view text, std::size_t offset) {
  // The lexer counts every character read, the end of input included, so offset may be size + 1.
  const std::string_view before = text.substr(0, std::min(offset, text.size()));
  const std::size_t newlines = static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t last_newline = before.rfind('\n');
  const std::size_t line_start = last_newline == std::string_view::npos ? 0 : last_newline + 1;
  return {static_cast<int>(newlines + 1), static_cast<int>(std::max<std::size_t>(offset - line_start, 1))};
}

std::string Printable(std::string_view text, std::size_t max_length) {
  std::string out;
  for (const char c : text) {
    if (out.size() >= max_length) {
      out += "...";
      break;
    }
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    }
  }
  return out;
}

std::optional<nlohmann::ordered_json> ReadJson(std::string_view text, std::vector<Diagnostic>& diagnostics,
                                               std::size_t max_bytes) {
  if (text.size() > max_bytes) {
    diagnostics.push_back({Severity::kError, "",
                           "the text is " + std::to_string(text.size()) + " bytes, more than the " +
                               std::to_string(max_bytes) + " a preset may have"});
    return std::nullopt;
  }
  if (const std::optional<std::string> encoding = WideEncoding(text)) {
    diagnostics.push_back(
        {Severity::kError, "", "the text is " + *encoding + ", not UTF-8; save it as UTF-8"});
    return std::nullopt;
  }
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    diagnostics.push_back({Severity::kError, "", "the file is empty (expected a JSON object)"});
    return std::nullopt;
  }
  DocumentBuilder builder(text, diagnostics);
  const bool parsed =
      Json::sax_parse(text.begin(), text.end(), &builder, nlohmann::json::input_format_t::json,
                      /*strict=*/true, /*ignore_comments=*/false);
  if (!parsed || builder.Failed()) return std::nullopt;
  // nlohmann's lexer takes a NUL byte for the end of the input: a document parsed up to one would hide
  // what follows it (a NUL inside a string or a value is a syntax error above).
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const TextPosition position = PositionOfOffset(text, nul + 1);
    diagnostics.push_back({Severity::kError, "", "a NUL byte: a preset is UTF-8 text without NUL bytes",
                           position.line, position.column});
    return std::nullopt;
  }
  return builder.TakeRoot();
}

}  // namespace sky::presets::internal

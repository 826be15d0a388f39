// tools/meshio/src/text.hpp — lines, tokens and numbers of the text formats (internal).
//
// One grammar of numbers for every text format, stricter than strtod and exactly the subset
// that libstdc++'s num_get (which OpenMesh's readers use) reads the same way:
//   integer  [+-]?[0-9]+
//   decimal  [+-]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?
// No hex floats, no "inf"/"nan" (recognised only to say so), no locale.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rayproof::meshio::detail {

/// A line of the file (without its '\n' and a trailing '\r') and its 1-based number.
struct Line {
    std::string_view text;
    std::uint64_t number = 0;
    std::size_t offset = 0; ///< byte offset of the line's first character
};

/// Iterates over the lines of a text.
class LineReader {
public:
    explicit LineReader(std::string_view content) noexcept : s_(content) {}
    /// The next line, or false at the end.
    bool next(Line& line) noexcept;
    /// The line on which the end of the file is: the last line, or the one after it when the
    /// file ends with '\n' (where the missing text would have had to start).
    std::uint64_t eof_line() const noexcept;
    std::size_t offset() const noexcept { return pos_; }

private:
    std::string_view s_;
    std::size_t pos_ = 0;
    std::uint64_t line_ = 0;
};

/// Whitespace between tokens: space, \t, \r, \v, \f.
inline bool is_blank_char(char c) noexcept { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// Splits a line into whitespace-separated tokens (views into the line).
void split_tokens(std::string_view line, std::vector<std::string_view>& out);

/// The line up to its first '#'.
std::string_view strip_comment(std::string_view line) noexcept;

/// True when the line holds only whitespace.
bool is_blank(std::string_view line) noexcept;

bool is_integer_token(std::string_view t) noexcept;
bool is_decimal_token(std::string_view t) noexcept;
/// An integer token with a '-' sign and a non-zero digit.
bool is_negative_integer(std::string_view t) noexcept;
/// "inf", "-infinity", "nan", "NaN(...)"... — spellings strtod would accept as non-finite.
bool is_nonfinite_spelling(std::string_view t) noexcept;

/// A decimal token (is_decimal_token) rounded to double / float, correctly (strtod_l/strtof_l in
/// the C locale, as libstdc++ does). Overflow gives ±inf; underflow the rounded value.
double decimal_to_double(std::string_view t);
float decimal_to_float(std::string_view t);

/// An integer token's value if it fits in [lo, hi].
std::optional<std::int64_t> integer_value(std::string_view t, std::int64_t lo, std::int64_t hi) noexcept;

/// A token quoted for a message: 'abc', shortened to 32 characters, non-printable bytes as \xNN.
std::string quote(std::string_view t);

/// Throws MeshError unless text (the first `size` bytes of a file, or all of it) is plain text:
/// no NUL byte ("not a text file") and no control character other than tab, LF and CR. OpenMesh
/// and the validators disagree on what the others are (its OBJ and STL readers skip lines that
/// start with a vertical tab or form feed; its stream extraction takes them for spaces).
void reject_control_characters(std::string_view text, const std::string& file);

/// "1st", "2nd", "3rd", "4th", ...
std::string ordinal(std::uint64_t n);

} // namespace rayproof::meshio::detail

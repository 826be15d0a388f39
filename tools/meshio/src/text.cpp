// tools/meshio/src/text.cpp — lines, tokens and numbers of the text formats.
#include "text.hpp"

#include "rayproof/meshio/mesh_error.hpp"

#include <cerrno>
#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <locale.h>

namespace rayproof::meshio::detail {

bool LineReader::next(Line& line) noexcept
{
    if (pos_ >= s_.size()) return false;
    const std::size_t end = s_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? s_.size() : end;
    std::string_view text = s_.substr(pos_, stop - pos_);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    line.text = text;
    line.number = ++line_;
    line.offset = pos_;
    pos_ = end == std::string_view::npos ? s_.size() : end + 1;
    return true;
}

std::uint64_t LineReader::eof_line() const noexcept
{
    // Number of '\n' in the whole text, plus one: the line the end of the file is on.
    std::uint64_t n = 1;
    for (char c : s_) n += c == '\n';
    return n;
}

void split_tokens(std::string_view line, std::vector<std::string_view>& out)
{
    out.clear();
    std::size_t i = 0;
    const std::size_t n = line.size();
    while (i < n) {
        while (i < n && is_blank_char(line[i])) ++i;
        if (i >= n) break;
        const std::size_t start = i;
        while (i < n && !is_blank_char(line[i])) ++i;
        out.push_back(line.substr(start, i - start));
    }
}

std::string_view strip_comment(std::string_view line) noexcept
{
    const std::size_t hash = line.find('#');
    return hash == std::string_view::npos ? line : line.substr(0, hash);
}

bool is_blank(std::string_view line) noexcept
{
    for (char c : line)
        if (!is_blank_char(c)) return false;
    return true;
}

namespace {

bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

char lower(char c) noexcept { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// The C locale, once: strtod/strtof must not see the global locale's decimal point.
locale_t c_locale()
{
    static const locale_t loc = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
    return loc;
}

} // namespace

bool is_integer_token(std::string_view t) noexcept
{
    std::size_t i = 0;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (i >= t.size()) return false;
    for (; i < t.size(); ++i)
        if (!is_digit(t[i])) return false;
    return true;
}

bool is_negative_integer(std::string_view t) noexcept
{
    if (!is_integer_token(t) || t[0] != '-') return false;
    return t.find_first_not_of('0', 1) != std::string_view::npos;
}

bool is_decimal_token(std::string_view t) noexcept
{
    std::size_t i = 0;
    const std::size_t n = t.size();
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < n && is_digit(t[i])) ++i, ++digits;
    if (i < n && t[i] == '.') {
        ++i;
        while (i < n && is_digit(t[i])) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < n && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
        std::size_t exp_digits = 0;
        while (i < n && is_digit(t[i])) ++i, ++exp_digits;
        if (exp_digits == 0) return false;
    }
    return i == n;
}

bool is_nonfinite_spelling(std::string_view t) noexcept
{
    if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.remove_prefix(1);
    auto starts = [&](std::string_view word) {
        if (t.size() < word.size()) return false;
        for (std::size_t i = 0; i < word.size(); ++i)
            if (lower(t[i]) != word[i]) return false;
        return true;
    };
    return (starts("inf") && (t.size() == 3 || (t.size() == 8 && starts("infinity")))) ||
           (starts("nan") && (t.size() == 3 || t[3] == '('));
}

double decimal_to_double(std::string_view t)
{
    const std::string s(t);
    return strtod_l(s.c_str(), nullptr, c_locale());
}

float decimal_to_float(std::string_view t)
{
    const std::string s(t);
    return strtof_l(s.c_str(), nullptr, c_locale());
}

std::optional<std::int64_t> integer_value(std::string_view t, std::int64_t lo, std::int64_t hi) noexcept
{
    if (!is_integer_token(t)) return std::nullopt;
    bool neg = false;
    std::size_t i = 0;
    if (t[0] == '+' || t[0] == '-') neg = t[i++] == '-';
    // Accumulate the magnitude, saturating well above any bound we use (|lo|, |hi| < 2^62).
    std::uint64_t m = 0;
    constexpr std::uint64_t cap = std::uint64_t{1} << 62;
    for (; i < t.size(); ++i) {
        m = m * 10 + static_cast<std::uint64_t>(t[i] - '0');
        if (m > cap) return std::nullopt;
    }
    const std::int64_t v = neg ? -static_cast<std::int64_t>(m) : static_cast<std::int64_t>(m);
    if (v < lo || v > hi) return std::nullopt;
    return v;
}

std::string quote(std::string_view t)
{
    constexpr std::size_t max_len = 32;
    std::string out = "'";
    for (std::size_t i = 0; i < t.size() && i < max_len; ++i) {
        const auto c = static_cast<unsigned char>(t[i]);
        if (c >= 0x20 && c < 0x7f && c != '\'') {
            out += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        }
    }
    if (t.size() > max_len) out += "...";
    out += "'";
    return out;
}

void reject_control_characters(std::string_view text, const std::string& file)
{
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 || c == '\t' || c == '\n' || c == '\r') continue;
        std::uint64_t line = 1;
        for (std::size_t k = 0; k < i; ++k) line += text[k] == '\n';
        if (c == 0) throw MeshError::at_line(file, line, "NUL byte at byte " + std::to_string(i) + ": this is not a text file");
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", c);
        throw MeshError::at_line(file, line,
                                 std::string("control character ") + hex + " at byte " + std::to_string(i) +
                                     " (text files may contain tab, LF and CR only)");
    }
}

std::string ordinal(std::uint64_t n)
{
    const char* suffix = "th";
    if (n % 100 < 11 || n % 100 > 13) {
        if (n % 10 == 1) suffix = "st";
        else if (n % 10 == 2) suffix = "nd";
        else if (n % 10 == 3) suffix = "rd";
    }
    return std::to_string(n) + suffix;
}

} // namespace rayproof::meshio::detail

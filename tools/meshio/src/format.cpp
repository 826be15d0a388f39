// tools/meshio/src/format.cpp — format names, extensions and content sniffing.
#include "rayproof/meshio/format.hpp"

#include <cstdint>
#include <cstring>

#include "text.hpp"

namespace rayproof::meshio {

const char* format_name(Format format) noexcept
{
    switch (format) {
    case Format::off: return "OFF";
    case Format::obj: return "OBJ";
    case Format::ply: return "PLY";
    case Format::stl: return "STL";
    }
    return "?";
}

std::optional<Format> format_from_extension(std::string_view path) noexcept
{
    const std::size_t slash = path.find_last_of("/\\");
    const std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
    const std::size_t dot = base.rfind('.');
    if (dot == std::string_view::npos || dot == 0) return std::nullopt;
    const std::string_view ext = base.substr(dot + 1);
    if (ext.size() != 3) return std::nullopt;
    char e[3];
    for (int i = 0; i < 3; ++i) {
        const char c = ext[static_cast<std::size_t>(i)];
        e[i] = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    }
    const std::string_view x(e, 3);
    if (x == "off") return Format::off;
    if (x == "obj") return Format::obj;
    if (x == "ply") return Format::ply;
    if (x == "stl") return Format::stl;
    return std::nullopt;
}

std::optional<Format> sniff_format(std::string_view content) noexcept
{
    using namespace detail;
    // Binary STL first: the size rule is exact and its header may say anything.
    if (content.size() >= 84) {
        const auto* b = reinterpret_cast<const unsigned char*>(content.data()) + 80;
        const std::uint64_t n = std::uint64_t{b[0]} | std::uint64_t{b[1]} << 8 | std::uint64_t{b[2]} << 16 |
                                std::uint64_t{b[3]} << 24;
        if (84 + 50 * n == content.size()) return Format::stl;
    }
    LineReader lines(content);
    Line line;
    std::vector<std::string_view> tok;
    bool first = true;
    while (lines.next(line)) {
        if (first) {
            split_tokens(line.text, tok);
            if (tok.size() == 1 && (tok[0] == "ply" || tok[0] == "PLY")) return Format::ply;
            if (!tok.empty() && (tok[0] == "solid" || tok[0] == "SOLID") &&
                std::memchr(content.data(), '\0', content.size()) == nullptr)
                return Format::stl;
            first = false;
        }
        split_tokens(strip_comment(line.text), tok);
        if (tok.empty()) continue;
        const std::string_view t = tok[0];
        if (t.size() >= 3 && t.substr(t.size() - 3) == "OFF") return Format::off;
        for (const char* k : {"v", "vt", "vn", "f", "o", "g", "s", "l", "p", "mtllib", "usemtl"})
            if (t == k) return Format::obj;
        return std::nullopt;
    }
    return std::nullopt;
}

} // namespace rayproof::meshio

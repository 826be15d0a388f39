// tools/meshio/src/stl_reader.cpp — the STL validator (ASCII and binary).
//
// Flavour (as OpenMesh decides it for files): binary when the size is exactly 84 + 50·n, n the
// little-endian uint32 at byte 80; otherwise ASCII if the content starts with "solid" and has no
// NUL byte; otherwise binary (and then the size is wrong, which is reported).
//
// Binary: 80-byte header, n, then n records of normal (ignored), three vertices (finite
// float32) and a 2-byte attribute (ignored); exactly 84 + 50·n bytes.
// ASCII, one statement per line, keywords in any case, blank lines anywhere except inside a
// loop (OpenMesh takes the three lines after "outer loop" as its vertices):
//   solid [name]
//     facet normal ni nj nk        (the normal is ignored and may be nan/inf)
//       outer loop                 ("outer" spelt outer or OUTER: the only spellings OpenMesh sees)
//         vertex x y z             (exactly three; finite, float range)
//       endloop
//     endfacet
//   endsolid [name]
// repeated for several solids; a solid's name must not contain "outer"/"OUTER" (OpenMesh would
// take the line for a facet).
//
// STL is a float32 format: ASCII coordinates are rounded to float, like the binary ones, so both
// flavours of one mesh load identically. Vertices are merged exactly as OpenMesh merges them
// (a std::map with its comparator: coordinates equal within FLT_MIN, in file order), and faces
// whose merged corners coincide are kept as degenerate triangles (OpenMesh drops them).
#include <cfloat>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "parsed_mesh.hpp"
#include "text.hpp"
#include "values.hpp"

namespace rayproof::meshio::detail {

namespace {

// OpenMesh's STL vertex comparator (STLReader.cc, CmpVec with eps = FLT_MIN), in float.
struct OpenMeshCmpVec {
    bool operator()(const std::array<float, 3>& a, const std::array<float, 3>& b) const
    {
        const float eps = FLT_MIN;
        if (std::fabs(a[0] - b[0]) <= eps) {
            if (std::fabs(a[1] - b[1]) <= eps) return a[2] < b[2] - eps;
            return a[1] < b[1] - eps;
        }
        return a[0] < b[0] - eps;
    }
};

class StlMerger {
public:
    explicit StlMerger(ParsedMesh& out) : out_(out) {}
    std::uint32_t vertex(const std::array<float, 3>& f, Position where)
    {
        // The same find-then-insert sequence as OpenMesh, so that the same tree gives the same
        // answers even where the comparator is not transitive.
        const auto it = map_.find(f);
        if (it != map_.end()) return it->second;
        const auto index = static_cast<std::uint32_t>(out_.vertices.size());
        out_.add_vertex(Vec3<double>(f[0], f[1], f[2]), f, where);
        map_[f] = index;
        return index;
    }

private:
    ParsedMesh& out_;
    std::map<std::array<float, 3>, std::uint32_t, OpenMeshCmpVec> map_;
};

bool iequals(std::string_view a, std::string_view b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
        if (x != y) return false;
    }
    return true;
}

std::uint32_t le32(const unsigned char* b)
{
    return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
}

bool starts_with_solid(std::string_view s)
{
    std::size_t i = 0;
    while (i < s.size() && (is_blank_char(s[i]) || s[i] == '\n')) ++i;
    return s.size() - i >= 5 && iequals(s.substr(i, 5), "solid");
}

ParsedMesh parse_binary(std::string_view s, const std::string& name)
{
    ParsedMesh out;
    const bool solid = starts_with_solid(s);
    const std::string hint = solid ? " (it starts with 'solid' but is not a valid ASCII STL: read as binary)" : "";
    if (s.size() < 84)
        throw MeshError::at_byte(name, s.size(),
                                 "truncated binary STL: the header and triangle count need 84 bytes, the file has " +
                                     std::to_string(s.size()) + hint);
    const auto* b = reinterpret_cast<const unsigned char*>(s.data());
    const std::uint64_t n = le32(b + 80);
    const std::uint64_t expected = 84 + 50 * n;
    if (s.size() < expected)
        throw MeshError::at_byte(name, s.size(),
                                 "truncated binary STL: " + std::to_string(n) + " triangles need " +
                                     std::to_string(expected) + " bytes, the file has " + std::to_string(s.size()) + hint);
    if (s.size() > expected)
        throw MeshError::at_byte(name, expected,
                                 std::to_string(s.size() - expected) + " trailing bytes after the " + std::to_string(n) +
                                     " triangles the header declares" + hint);
    out.vertices.reserve(static_cast<std::size_t>(n / 2 + 3));
    StlMerger merge(out);
    for (std::uint64_t t = 0; t < n; ++t) {
        const std::size_t rec = static_cast<std::size_t>(84 + 50 * t);
        for (int k = 0; k < 3; ++k) {
            const std::size_t at = rec + 12 + 12 * static_cast<std::size_t>(k);
            std::array<float, 3> f{};
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t u = le32(b + at + 4 * static_cast<std::size_t>(c));
                std::memcpy(&f[static_cast<std::size_t>(c)], &u, 4);
                if (!std::isfinite(f[static_cast<std::size_t>(c)]))
                    throw MeshError::at_byte(name, at + 4 * static_cast<std::size_t>(c),
                                             "non-finite coordinate of vertex " + std::to_string(k) + " of triangle " +
                                                 std::to_string(t));
            }
            out.face_indices.push_back(merge.vertex(f, {false, at}));
        }
        out.end_face({false, rec});
    }
    out.openmesh_binary = true;
    return out;
}

ParsedMesh parse_ascii(std::string_view s, const std::string& name)
{
    reject_control_characters(s, name);
    ParsedMesh out;
    StlMerger merge(out);
    enum class State { top, solid, facet, loop, endloop, endfacet } state = State::top;
    int corner = 0;
    std::uint64_t facet_line = 0, solids = 0;
    std::string solid_name;
    std::vector<std::string_view> tok;
    LineReader lines(s);
    Line line;
    auto fail = [&](const std::string& m) -> void { throw MeshError::at_line(name, line.number, m); };
    auto no_outer = [&](std::string_view text) {
        if (text.find("outer") != std::string_view::npos || text.find("OUTER") != std::string_view::npos)
            fail("a solid name containing 'outer' (OpenMesh's reader would take this line for a facet)");
    };
    while (lines.next(line)) {
        split_tokens(line.text, tok);
        if (tok.empty()) {
            if (state == State::loop)
                fail("blank line inside 'outer loop' (OpenMesh's reader takes the three lines after 'outer loop' as "
                     "the vertices)");
            continue;
        }
        const std::string_view k = tok[0];
        switch (state) {
        case State::top:
            if (!iequals(k, "solid")) fail("expected 'solid', found " + quote(k));
            no_outer(line.text);
            ++solids;
            state = State::solid;
            break;
        case State::solid:
            if (iequals(k, "endsolid")) {
                no_outer(line.text);
                state = State::top;
                break;
            }
            if (!iequals(k, "facet")) fail("expected 'facet normal' or 'endsolid', found " + quote(k));
            if (tok.size() != 5 || !iequals(tok[1], "normal"))
                fail("expected 'facet normal ni nj nk'");
            for (int i = 2; i < 5; ++i)
                if (!is_decimal_token(tok[static_cast<std::size_t>(i)]) && !is_nonfinite_spelling(tok[static_cast<std::size_t>(i)]))
                    fail("expected a number for the facet normal, found " + quote(tok[static_cast<std::size_t>(i)]));
            facet_line = line.number;
            state = State::facet;
            break;
        case State::facet:
            if (!(iequals(k, "outer") && tok.size() == 2 && iequals(tok[1], "loop")))
                fail("expected 'outer loop', found " + quote(line.text));
            if (k != "outer" && k != "OUTER")
                fail("'outer' spelt " + quote(k) + ": OpenMesh's reader recognises only 'outer' and 'OUTER'");
            corner = 0;
            state = State::loop;
            break;
        case State::loop: {
            if (!iequals(k, "vertex")) fail("expected 'vertex x y z' (" + ordinal(static_cast<std::uint64_t>(corner) + 1) + " of 3), found " + quote(k));
            if (tok.size() != 4)
                fail("'vertex' needs 3 coordinates, found " + std::to_string(tok.size() - 1));
            std::array<float, 3> f{};
            static const char* const axis[3] = {"x", "y", "z"};
            for (std::size_t c = 0; c < 3; ++c)
                coordinate_value(tok[c + 1], f[c], name, line.number,
                                 std::string(axis[c]) + " coordinate of vertex " + std::to_string(corner) + " of facet " +
                                     std::to_string(out.face_count()));
            out.face_indices.push_back(merge.vertex(f, {true, line.number}));
            if (++corner == 3) state = State::endloop;
            break;
        }
        case State::endloop:
            if (!(iequals(k, "endloop") && tok.size() == 1)) fail("expected 'endloop' after 3 vertices, found " + quote(line.text));
            state = State::endfacet;
            break;
        case State::endfacet:
            if (!(iequals(k, "endfacet") && tok.size() == 1)) fail("expected 'endfacet', found " + quote(line.text));
            out.end_face({true, facet_line});
            state = State::solid;
            break;
        }
    }
    if (state != State::top || solids == 0) {
        line.number = lines.eof_line();
        static const char* const expected[] = {"'solid'", "'facet normal' or 'endsolid'", "'outer loop'", "'vertex'",
                                               "'endloop'", "'endfacet'"};
        fail(std::string("unexpected end of file: expected ") + expected[static_cast<int>(state)]);
    }
    return out;
}

} // namespace

ParsedMesh parse_stl(std::string_view content, const std::string& name)
{
    bool binary = false;
    if (content.size() >= 84) {
        const std::uint64_t n = le32(reinterpret_cast<const unsigned char*>(content.data()) + 80);
        binary = 84 + 50 * n == content.size();
    }
    if (!binary) binary = !(starts_with_solid(content) && std::memchr(content.data(), '\0', content.size()) == nullptr);
    ParsedMesh out = binary ? parse_binary(content, name) : parse_ascii(content, name);
    out.openmesh_extension = ".stl";
    out.face_filter = OpenMeshFaceFilter::stl_nondegenerate;
    out.openmesh_input.assign(content.data(), content.size());
    return out;
}

} // namespace rayproof::meshio::detail

// tools/meshio/src/off_reader.cpp — the OFF validator (Geomview's Object File Format, ASCII).
//
// Accepted grammar, one item per line ('#' starts a comment anywhere; blank lines anywhere):
//   [ST][C][N]OFF                      the header, alone on its line
//   nv nf ne                           three non-negative integers (ne is ignored)
//   x y z [nx ny nz] [colour] [u v]    nv vertex lines: N, C, ST as the header announces;
//                                      colour = 1, 3 or 4 numbers
//   n i_1 ... i_n [colour]             nf face lines: n >= 3, 0 <= i < nv, colour = 0, 1, 3 or 4
//                                      numbers
// and nothing but blank lines and comments after the last face. Rejected with a reason: 4OFF and
// nOFF (dimension other than 3), OFF BINARY, counts on the header line, missing or extra values.
//
// OpenMesh's OFF reader has no comments and, on streams, ignores the header's C/N/ST flags (it
// reads the rest of each vertex line and discards it, and never reads face colours), so it is
// given the file from the header on, with comments cut and face colours removed.
#include <string>
#include <vector>

#include "parsed_mesh.hpp"
#include "rayproof/meshio/format.hpp"
#include "text.hpp"
#include "values.hpp"

namespace rayproof::meshio::detail {

namespace {

struct OffHeader {
    bool st = false, c = false, n = false;
};

// [ST][C][N][4][n]OFF; returns false if the token is not of that shape. four_or_n reports the
// dimension prefixes rayproof does not read.
bool parse_header_token(std::string_view t, OffHeader& h, bool& four_or_n)
{
    std::size_t i = 0;
    four_or_n = false;
    if (t.substr(i, 2) == "ST") h.st = true, i += 2;
    if (t.substr(i, 1) == "C") h.c = true, i += 1;
    if (t.substr(i, 1) == "N") h.n = true, i += 1;
    if (t.substr(i, 1) == "4") four_or_n = true, i += 1;
    if (t.substr(i, 1) == "n") four_or_n = true, i += 1;
    return t.substr(i) == "OFF";
}

std::string header_hint(std::string_view content)
{
    const auto f = sniff_format(content);
    if (f && *f != Format::off) return std::string(" (the content looks like ") + format_name(*f) + ")";
    return "";
}

} // namespace

ParsedMesh parse_off(std::string_view content, const std::string& name)
{
    ParsedMesh out;
    out.openmesh_extension = ".off";
    out.face_filter = OpenMeshFaceFilter::none;
    std::string& om = out.openmesh_input;
    om.reserve(content.size() + 1);

    enum class State { header, counts, vertices, faces, done } state = State::header;
    OffHeader header;
    std::string header_token;
    std::uint64_t nv = 0, nf = 0, vertices_read = 0, faces_read = 0;
    std::vector<std::string_view> tok;
    LineReader lines(content);
    Line line;
    while (lines.next(line)) {
        const std::uint64_t ln = line.number;
        const std::string_view text = strip_comment(line.text);
        split_tokens(text, tok);
        if (tok.empty()) {
            if (state != State::header) om += '\n';
            continue;
        }
        switch (state) {
        case State::header: {
            bool four_or_n = false;
            if (!parse_header_token(tok[0], header, four_or_n))
                throw MeshError::at_line(name, ln,
                                         "expected the OFF header ([ST][C][N]OFF), found " + quote(tok[0]) +
                                             header_hint(content));
            if (four_or_n)
                throw MeshError::at_line(name, ln, quote(tok[0]) + ": only 3-dimensional OFF is supported (no 4OFF, nOFF)");
            if (tok.size() > 1 && tok[1] == "BINARY")
                throw MeshError::at_line(name, ln, "binary OFF is not supported");
            if (tok.size() > 1)
                throw MeshError::at_line(name, ln,
                                         "the header " + quote(tok[0]) +
                                             " must be alone on its line, the counts on the next (OpenMesh's reader "
                                             "expects them there)");
            header_token = std::string(tok[0]);
            om.append(text);
            om += '\n';
            state = State::counts;
            break;
        }
        case State::counts: {
            if (tok.size() != 3)
                throw MeshError::at_line(name, ln,
                                         "expected 3 counts 'vertices faces edges', found " + std::to_string(tok.size()) +
                                             " value" + (tok.size() == 1 ? "" : "s"));
            constexpr std::uint64_t max_count = 0xFFFFFFFFu; // 32-bit indices (and OpenMesh's unsigned)
            nv = count_value(tok[0], max_count, name, ln, "vertex count");
            nf = count_value(tok[1], max_count, name, ln, "face count");
            count_value(tok[2], max_count, name, ln, "edge count");
            out.vertices.reserve(plausible_count(nv, content.size(), 6));
            out.vertices_f.reserve(plausible_count(nv, content.size(), 6));
            out.vertex_where.reserve(plausible_count(nv, content.size(), 6));
            out.face_where.reserve(plausible_count(nf, content.size(), 8));
            out.face_start.reserve(plausible_count(nf, content.size(), 8) + 1);
            om.append(text);
            om += '\n';
            state = nv > 0 ? State::vertices : (nf > 0 ? State::faces : State::done);
            break;
        }
        case State::vertices: {
            const std::uint64_t number = vertices_read; // vertices are numbered from 0, as faces index them
            const std::size_t fixed = 3 + (header.n ? 3 : 0) + (header.st ? 2 : 0);
            const std::size_t extra = tok.size() < fixed ? 0 : tok.size() - fixed;
            const bool colour_ok = header.c ? (extra == 1 || extra == 3 || extra == 4) : extra == 0;
            if (tok.size() < 3)
                throw MeshError::at_line(name, ln,
                                         "vertex " + std::to_string(number) + " has " + std::to_string(tok.size()) +
                                             " value" + (tok.size() == 1 ? "" : "s") + ", expected 3 coordinates");
            if (tok.size() < fixed || !colour_ok) {
                std::string expect = "3 coordinates";
                if (header.n) expect += ", 3 normal components";
                if (header.c) expect += ", a colour of 1, 3 or 4 values";
                if (header.st) expect += ", 2 texture coordinates";
                throw MeshError::at_line(name, ln,
                                         "vertex " + std::to_string(number) + " has " + std::to_string(tok.size()) +
                                             " values; " + quote(header_token) + " vertices have " + expect);
            }
            std::array<float, 3> f{};
            const Vec3<double> v = vertex_value(tok.data(), f, name, ln, number);
            for (std::size_t k = 3; k < tok.size(); ++k)
                real_value(tok[k], name, ln, "value " + std::to_string(k + 1) + " of vertex " + std::to_string(number));
            out.add_vertex(v, f, {true, ln});
            om.append(text);
            om += '\n';
            if (++vertices_read == nv) state = nf > 0 ? State::faces : State::done;
            break;
        }
        case State::faces: {
            const std::uint64_t number = faces_read;
            const std::string face = "face " + std::to_string(number);
            const std::uint64_t arity = count_value(tok[0], 0xFFFFFFFFu, name, ln, "vertex count of " + face);
            if (arity < 3)
                throw MeshError::at_line(name, ln,
                                         face + " has " + std::to_string(arity) + " vertices, at least 3 needed");
            if (tok.size() - 1 < arity)
                throw MeshError::at_line(name, ln,
                                         face + " lists " + std::to_string(tok.size() - 1) + " of its " +
                                             std::to_string(arity) + " vertex indices");
            for (std::uint64_t k = 1; k <= arity; ++k) {
                const std::string_view t = tok[k];
                if (!is_integer_token(t))
                    throw MeshError::at_line(name, ln, "expected an integer vertex index in " + face + ", found " + quote(t));
                if (is_negative_integer(t))
                    throw MeshError::at_line(name, ln, "negative vertex index " + quote(t) + " in " + face);
                const auto idx = integer_value(t, 0, static_cast<std::int64_t>(nv) - 1);
                if (!idx)
                    throw MeshError::at_line(name, ln,
                                             "vertex index " + quote(t) + " in " + face + " is out of range (" +
                                                 std::to_string(nv) + " vertices)");
                out.face_indices.push_back(static_cast<std::uint32_t>(*idx));
            }
            const std::size_t colour = tok.size() - 1 - static_cast<std::size_t>(arity);
            if (!(colour == 0 || colour == 1 || colour == 3 || colour == 4))
                throw MeshError::at_line(name, ln,
                                         face + " has " + std::to_string(colour) +
                                             " values after its indices; a face colour has 1, 3 or 4");
            for (std::size_t k = 1 + static_cast<std::size_t>(arity); k < tok.size(); ++k)
                real_value(tok[k], name, ln, "colour value of " + face);
            out.end_face({true, ln});
            // OpenMesh gets the face without its colour.
            const std::string_view last = tok[static_cast<std::size_t>(arity)];
            om.append(text.substr(0, static_cast<std::size_t>(last.data() + last.size() - text.data())));
            om += '\n';
            if (++faces_read == nf) state = State::done;
            break;
        }
        case State::done:
            throw MeshError::at_line(name, ln,
                                     "trailing content " + quote(tok[0]) + " after the last face (the header declares " +
                                         std::to_string(nf) + " face" + (nf == 1 ? "" : "s") + ")");
        }
    }
    const std::uint64_t eof = lines.eof_line();
    switch (state) {
    case State::header: throw MeshError::at_line(name, eof, "unexpected end of file: no OFF header");
    case State::counts: throw MeshError::at_line(name, eof, "unexpected end of file: expected the counts line");
    case State::vertices:
        throw MeshError::at_line(name, eof,
                                 "unexpected end of file: " + std::to_string(vertices_read) + " of " +
                                     std::to_string(nv) + " vertices read");
    case State::faces:
        throw MeshError::at_line(name, eof,
                                 "unexpected end of file: " + std::to_string(faces_read) + " of " + std::to_string(nf) +
                                     " faces read");
    case State::done: break;
    }
    return out;
}

} // namespace rayproof::meshio::detail
